// Part 3 of the registry, second half: matrices, interpolation and the arcball
// (Quaternion to Matrix … Arcball Version).
import type { Section } from './types';

const tex = String.raw;

const L = tex`\begin{bmatrix} w & -z & y & x \\ z & w & -x & y \\ -y & x & w & z \\ -x & -y & -z & w \end{bmatrix}`;
const R = tex`\begin{bmatrix} w & -z & y & -x \\ z & w & -x & -y \\ -y & x & w & -z \\ x & y & z & w \end{bmatrix}`;
const P = tex`\begin{bmatrix} p_x \\ p_y \\ p_z \\ p_w \end{bmatrix}`;
const ROTATION = tex`\begin{bmatrix} 1 - 2(y^2 + z^2) & 2(xy - wz) & 2(xz + wy) & 0 \\ 2(xy + wz) & 1 - 2(x^2 + z^2) & 2(yz - wx) & 0 \\ 2(xz - wy) & 2(yz + wx) & 1 - 2(x^2 + y^2) & 0 \\ 0 & 0 & 0 & 1 \end{bmatrix}`;

/** Part 3's sections from "Quaternion to Matrix" to "Arcball Version", in the lecture's order. */
export const appliedSections: readonly Section[] = [
  {
    id: 'quaternions-as-matrices',
    title: 'The sandwich as a matrix',
    part: 'rotations',
    slides: ['Quaternion to Matrix', 'Left-Multiplication', 'Right-Multiplication', 'Full Action'],
    prose: [
      tex`Graphics hardware wants $4 \times 4$ matrices, so we turn the sandwich into one. First a clash of bookkeeping: quaternions put $w$ first, homogeneous points put it last, $p = (p_x, p_y, p_z, p_w)$. The slides keep the point's order, so the matrices below act on the column $(p_x, p_y, p_z, p_w)$.`,
      tex`Multiplying by a fixed quaternion is linear, so it is a matrix. Multiplying on the left, $qp$, gives one matrix; multiplying on the right by the inverse, $pq^{-1}$, gives another. Because multiplication is associative, $qpq^{-1} = q(pq^{-1})$: apply the right matrix, then the left one, or multiply the two matrices first.`,
      tex`For a unit quaternion the product is the familiar block: the $3 \times 3$ rotation matrix in the corner, its diagonal tidied with $w^2 + x^2 + y^2 + z^2 = 1$, and a $1$ that leaves $p_w$ alone. Change $q$ in the scene and compare the matrix with what it does.`,
    ],
    formulas: [
      tex`qp = L(q)\,p = ${L}${P}`,
      tex`q^{-1} = q^* = -xi - yj - zk + w \quad (N(q) = 1)`,
      tex`pq^{-1} = R(q^{-1})\,p = ${R}${P}`,
      tex`qpq^{-1} = ${L}\left(${R}${P}\right)`,
      tex`L(q)\,R(q^{-1}) = ${ROTATION} \quad (N(q) = 1)`,
    ],
    scene: {
      id: 'quaternion-matrix',
      title: 'From a quaternion to its rotation matrix and back',
      about:
        'Turn an aeroplane and read its quaternion as a matrix, live; then get the quaternion back from the matrix, by the trace formula and by the robust method, towards 180°.',
    },
    derivations: ['left-multiplication', 'right-multiplication', 'full-action'],
    deck: {
      lead: tex`Multiplying by a fixed quaternion is linear, so the sandwich $qpq^{-1}$ is a product of two $4 \times 4$ matrices. Turn the aeroplane in the scene and read its rotation matrix live.`,
      formula: 4,
    },
  },
  {
    id: 'back-from-a-matrix',
    title: 'From a rotation matrix back to a quaternion',
    part: 'rotations',
    slides: ['Rot. Matrix to Quaternion', 'Finding x, y, z:'],
    prose: [
      tex`Going back, read the quaternion off the matrix. The diagonal gives $w$: add it up and the squares collect into $a_{11} + a_{22} + a_{33} + 1 = 4w^2$. The off-diagonal pairs give the rest, because their symmetric parts cancel when you subtract: $a_{32} - a_{23} = 4wx$.`,
      tex`Two warnings. The slide drops the factor $2$ of the matrix entries, so it gets $2wx$ and divides by $2w$; the divisor is $4w$ (see the note). And even the corrected formula fails near a half-turn, where $w \to 0$ and you divide by almost nothing. Robust code (Shepperd's method) computes all of $4w^2, 4x^2, 4y^2, 4z^2$ from the diagonal, takes the square root of the largest, and finds the other three from sums and differences of opposite off-diagonal entries.`,
      tex`The sign of that root is free: $q$ and $-q$ come out of the same matrix, just as Uniqueness said. Try a $180^\circ$ rotation in the scene and compare the two methods.`,
    ],
    formulas: [
      tex`a_{11} + a_{22} + a_{33} + 1 = 4 - 4(x^2 + y^2 + z^2) = 4w^2, \qquad w = \tfrac{1}{2}\sqrt{a_{11} + a_{22} + a_{33} + 1}`,
      tex`a_{32} - a_{23} = 2(yz + wx) - 2(yz - wx) = 4wx`,
      tex`x = \frac{a_{32} - a_{23}}{4w}, \qquad y = \frac{a_{13} - a_{31}}{4w}, \qquad z = \frac{a_{21} - a_{12}}{4w}`,
      tex`4x^2 = 1 + a_{11} - a_{22} - a_{33}, \quad 4y^2 = 1 - a_{11} + a_{22} - a_{33}, \quad 4z^2 = 1 - a_{11} - a_{22} + a_{33}`,
    ],
    derivations: ['matrix-to-quaternion'],
    deck: {
      lead: tex`The diagonal gives $w$ through the trace, $4w^2 = a_{11} + a_{22} + a_{33} + 1$, and differences of opposite entries give $x$, $y$, $z$. Near a half-turn $w \to 0$, so robust code starts from the largest component.`,
      formula: 2,
    },
  },
  {
    id: 'conventions-in-code',
    title: 'Other tools write the same quaternion differently',
    part: 'rotations',
    slides: ['Finding x, y, z:'],
    prose: [
      tex`Leave this page for code and the first quaternion you meet may not look like the lecture's. Paste one into the scene: it names the tool whose syntax it recognised and turns the aeroplane by it. The slides write $q = (w, x, y, z)$; three.js, Unity, ROS, glTF and SciPy store $(x, y, z, w)$, and Eigen takes $w$ first in its constructor but stores it last. Four bare numbers cannot say which end $w$ is on, so the scene reads them both ways and asks you to decide: for a turn about one axis, the number that is $\cos\frac{\theta}{2}$ is $w$, and the identity prints as $(1, 0, 0, 0)$ or $(0, 0, 0, 1)$.`,
      tex`Three more things differ between tools. The product rule: Hamilton's $ij = k$ (the lecture) or JPL's $ij = -k$, which multiplies in the opposite order. The sense: an active $q$ moves points, $p' = qpq^{-1}$, while a passive one re-expresses them in turned axes, which is the inverse turn $q^*$. And the axes: Unity's $z$ points into the screen, a left-handed frame, and ROS and Blender put $z$ up. A mirror keeps $w$ and flips the vector part as a pseudovector, so moving a quaternion from Unity to three.js negates $x$ and $y$, not $z$. The folded tables hold the checks that tell these apart and the same rotation written for every tool.`,
    ],
    formulas: [
      tex`q = (w, x, y, z) \;\;\text{(the lecture, Eigen, MATLAB, Blender)}`,
      tex`q = [x, y, z, w] \;\;\text{(three.js, Unity, ROS, glTF, SciPy)}`,
      tex`\text{JPL: } ij = -k, \quad q_1 \otimes q_2 = q_2 q_1 \qquad \text{passive: } R = M^{\mathsf T}, \quad q \mapsto q^*`,
      tex`\text{Unity} \to \text{three.js:} \quad (x, y, z) \mapsto (x, y, -z), \qquad (x, y, z, w) \mapsto (-x, -y, z, w)`,
    ],
    scene: {
      id: 'conventions',
      title: 'Every convention, read and written',
      about:
        'Paste a quaternion, Euler angles, an axis and angle or a matrix from three.js, Unity, ROS, Eigen, SciPy, MATLAB, glTF or Blender and see which rotation it is. Copy it out again in every tool’s syntax, or compare two tools side by side.',
    },
    derivations: [],
    deck: {
      lead: tex`Tools write the same rotation differently: $w$ first or last, Hamilton's or JPL's product, active or passive, left- or right-handed axes. Paste one into the scene to see which rotation it is.`,
      formula: 1,
    },
  },
  {
    id: 'the-3-sphere',
    title: 'Slerp on the 3-sphere, seen in 3-D',
    part: 'rotations',
    slides: ['Spherical Interpolation'],
    prose: [
      tex`Unit quaternions are the points of a sphere in four dimensions, $S^3$. We cannot draw it, but we can flatten it into space the way a map flattens the globe: the stereographic projection draws $q = (w, \vec v)$ at $\vec v/(1 + w)$, seen from the pole $-1$. It keeps angles, and every circle of $S^3$ lands as a circle, or as a straight line when it passes through the pole.`,
      tex`On this map a steady turn about one axis is a great circle through $1$ and $-1$: a straight line through the centre. Slerp runs along a great circle from $q_0$ to $q_1$, the short way or the long way round, and $-q$ sits on the far side of the pole from $q$. An arcball drag traces a path too, and a closed loop of the cursor brings $q$ back to its start.`,
    ],
    formulas: [
      tex`\vec p = \frac{\vec v}{1 + w}, \qquad w = \frac{1 - |\vec p|^2}{1 + |\vec p|^2}, \quad \vec v = \frac{2\vec p}{1 + |\vec p|^2}`,
    ],
    scene: {
      id: 'hypersphere',
      title: 'The 3-sphere of unit quaternions, projected into space',
      about:
        'The unit quaternions, flattened into space from the pole −1: q and −q, the great circle of one axis, slerp the short and the long way, and an arcball drag’s path.',
    },
    derivations: [],
    deck: {
      lead: tex`Stereographic projection from $-1$ draws the unit quaternions, the 3-sphere, in space. A steady turn about one axis shows as a line through the centre; slerp follows a great circle.`,
    },
  },
  {
    id: 'spherical-interpolation',
    title: 'Spherical interpolation',
    part: 'rotations',
    slides: ['Spherical Interpolation', 'Exponential Solution', 'Interpolation Hack'],
    prose: [
      tex`Unit quaternions live on a sphere in four dimensions, and turning steadily about one axis moves $q$ along a great circle of it. So to animate from $q_0$ to $q_1$, walk the great circle between them at constant speed. That is slerp, and the object turns at a steady rate about one fixed axis, which is exactly what Euler angles could not do.`,
      tex`The slides split a whole rotation $q$ into $n$ equal steps: find $r$ with $r^n = q$, so applying $r$ $n$ times does the whole turn. Since a unit vector squares to $-1$, just like $i$, the quaternion $(\cos\theta, \vec v\sin\theta)$ behaves like $\cos\theta + i\sin\theta$, and de Moivre's rule gives the root: $r = (\cos\tfrac{\theta}{n}, \vec v\sin\tfrac{\theta}{n})$. Each step turns by $2\theta/n$.`,
      tex`The slide says exponentials and roots are messy and nobody bothers; in fact they are short. $q = e^{\theta\vec v}$, so $q^t = (\cos t\theta, \vec v\sin t\theta)$, and slerp is $q_0(q_0^{-1}q_1)^t$. Find $\theta$ with atan2 of the vector part's length and $w$, and pick $q_1$ or $-q_1$, whichever is closer to $q_0$, for the short way round. In the scene, race slerp against interpolating Euler angles and matrix entries.`,
    ],
    formulas: [
      tex`\underbrace{rr\cdots r}_{n}\;p\;\underbrace{r^{-1}r^{-1}\cdots r^{-1}}_{n} = r^n p\,(r^n)^{-1} = qpq^{-1} \quad\text{when } r^n = q, \text{ i.e. } r = \sqrt[n]{q}`,
      tex`r = \left(\cos\frac{\theta}{n},\ \vec v\sin\frac{\theta}{n}\right) \quad\Longrightarrow\quad r^n = (\cos\theta,\ \vec v\sin\theta) = q`,
      tex`q = e^{\theta\vec v}, \qquad q^t = e^{t\theta\vec v} = (\cos t\theta,\ \vec v\sin t\theta), \qquad \theta = \operatorname{atan2}\bigl(\sqrt{x^2 + y^2 + z^2},\ w\bigr)`,
      tex`\operatorname{slerp}(q_0, q_1, t) = q_0\,(q_0^{-1}q_1)^t = \frac{\sin((1 - t)\Omega)\,q_0 + \sin(t\Omega)\,q_1}{\sin\Omega}`,
      tex`\cos\Omega = q_0 \cdot q_1 \ \ (\ge 0 \text{ after choosing the sign of } q_1)`,
    ],
    scene: {
      id: 'interpolation',
      title: 'Slerp and n equal steps, against Euler-angle and matrix interpolation',
      about:
        'Between two orientations, the aeroplane moves by slerp, by nlerp, by a lerp of matrices or of Euler angles; n equal steps mark the great circle, and the sign of q₁ picks the short or the long way.',
    },
    derivations: ['exponential-solution', 'interpolation-hack'],
    deck: {
      lead: tex`Slerp walks the great circle from $q_0$ to $q_1$ at constant speed, so the object turns steadily about one axis. Race it in the scene against Euler-angle and matrix interpolation.`,
      formula: 3,
    },
  },
  {
    id: 'arcball-controller',
    title: 'The arcball: from the screen onto a sphere',
    part: 'rotations',
    slides: ['Arcball Controller', '2D to 3D'],
    prose: [
      tex`The arcball lets a mouse turn an object as if it were a ball under glass. Press at one point, release at another; each point is lifted onto a virtual sphere, giving unit vectors $\vec u$ (start) and $\vec v$ (end), and the object turns along the great circle from one to the other.`,
      tex`Lifting a pixel takes three moves. Scale and shift it so the view spans $[-1, 1]$ with $y$ pointing up (screen $y$ grows downward, hence the flip); push any point outside the unit circle onto its rim; then set $z = \sqrt{1 - x^2 - y^2}$ so the point sits on the front of the sphere. Here $w$ and $h$ are the view's width and height, not a quaternion's $w$.`,
      tex`The slide's scaling, $2 - u_x/(0.5w)$, sends the left edge to $2$ and the right edge to $0$ instead of to $-1$ and $1$; the correct version is in the note. Drag in the scene and watch the lifted point follow the cursor, sliding along the rim once you leave the circle.`,
    ],
    formulas: [
      tex`u'_x = \frac{u_x}{0.5\,w} - 1, \qquad u'_y = 1 - \frac{u_y}{0.5\,h}`,
      tex`(u'_x, u'_y) \leftarrow \frac{(u'_x, u'_y)}{\sqrt{u'^2_x + u'^2_y}} \quad \text{if } u'^2_x + u'^2_y > 1`,
      tex`u'_z = \sqrt{1 - (u'^2_x + u'^2_y)}`,
    ],
    scene: {
      id: 'arcball',
      title: 'The arcball: follow the cursor, or Shoemake’s double angle',
      about:
        'Drag on a ball to turn the object: follow the cursor, or Shoemake’s double-angle arcball, where a closed loop of the cursor brings the object back.',
    },
    derivations: ['arcball-2d-to-3d'],
    deck: {
      lead: tex`Drag in the scene: each cursor position is scaled to $[-1, 1]$ with $y$ up, pushed onto the unit circle if outside it, and lifted onto the front of a sphere.`,
    },
  },
  {
    id: 'arcball-quaternion',
    title: 'Computing the arcball quaternion',
    part: 'rotations',
    slides: ['Computing a Quaternion'],
    prose: [
      tex`Make the two lifted points pure quaternions, $q_u = (0, \vec u)$ and $q_v = (0, \vec v)$. By the vector product rule, $-q_vq_u = (\vec u \cdot \vec v,\ \vec u \times \vec v) = (\cos\theta,\ \vec n\sin\theta)$, where $\theta$ is the angle between $\vec u$ and $\vec v$ and $\vec n$ the unit normal of their plane. As a rotation, that turns by $2\theta$ about $\vec n$: twice too far.`,
      tex`Its square root halves the angle: $q = \sqrt{-q_vq_u} = (\cos\tfrac{\theta}{2},\ \vec n\sin\tfrac{\theta}{2})$ turns by exactly $\theta$ and carries $\vec u$ onto $\vec v$, $qq_uq^{-1} = q_v$. The object follows the cursor. (When $\vec v = -\vec u$, any axis across $\vec u$ will do.)`,
      tex`The slide's check slips twice (see the note): it splits the root as $\sqrt{-q_v}\sqrt{q_u}$, which is not allowed for quaternions that do not commute, and it writes $qq_uq$ for $qq_uq^{-1}$. The result is right all the same, as the derivation shows step by step. The slide's "Look at slide 46!" points back to an earlier slide; the square roots it needs are the ones from the interpolation slides (Exponential Solution).`,
    ],
    formulas: [
      tex`q_u = (0, \vec u), \quad q_v = (0, \vec v), \quad q_u^{-1} = q_u^* = -q_u`,
      tex`-q_vq_u = (\vec u \cdot \vec v,\ \vec u \times \vec v) = (\cos\theta,\ \vec n\sin\theta)`,
      tex`q = \sqrt{-q_vq_u} = \left(\cos\frac{\theta}{2},\ \vec n\sin\frac{\theta}{2}\right)`,
      tex`qq_uq^{-1} = q_v`,
    ],
    derivations: ['arcball-computing-quaternion'],
    deck: {
      lead: tex`For lifted points $\vec u$ and $\vec v$, the quaternion $-q_vq_u = (\vec u \cdot \vec v,\ \vec u \times \vec v)$ turns by twice the angle between them. Its square root, $q = \sqrt{-q_vq_u}$, halves that and carries $\vec u$ onto $\vec v$.`,
      formula: 2,
    },
  },
  {
    id: 'arcball-double-angle',
    title: 'Shoemake’s arcball: twice the angle, on purpose',
    part: 'rotations',
    slides: ['Arcball Version'],
    prose: [
      tex`Shoemake's shortcut skips the square root: $q = q_vq_u^{-1}$. Since $q_u^{-1} = -q_u$, this is exactly $-q_vq_u$, the thing under the root, so it turns by $2\theta$: the object spins twice as fast as the point moves on the ball.`,
      tex`Why is that useful? The slide leaves it as a question. First, drags become independent of the path. A drag from $\vec u$ to $\vec v$ followed by one from $\vec v$ to $\vec t$ gives $(q_tq_v^{-1})(q_vq_u^{-1}) = q_tq_u^{-1}$, the same as dragging straight from $\vec u$ to $\vec t$. Move the cursor round any closed loop and the object comes back exactly where it started. The follow-the-cursor version $\sqrt{-q_vq_u}$ has no such law: a loop leaves a net twist.`,
      tex`Second, range: one drag across the whole ball, from the rim to the opposite rim, is $\theta = 180^\circ$ and turns the object a full $360^\circ$. In the scene, draw a loop with each version and compare where the object ends up.`,
    ],
    formulas: [
      tex`q = q_vq_u^{-1} = -q_vq_u = (\cos\theta,\ \vec n\sin\theta) \quad (\text{turns by } 2\theta)`,
      tex`(q_tq_v^{-1})(q_vq_u^{-1}) = q_tq_u^{-1}`,
    ],
    derivations: ['arcball-version'],
    deck: {
      lead: tex`Shoemake's arcball drops the square root, $q = q_vq_u^{-1}$, and turns by twice the angle. In return, drags compose, so a closed loop of the cursor brings the object back exactly.`,
      formula: 1,
    },
  },
];
