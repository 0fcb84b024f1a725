// Part 3 of the registry, first half: the action of a quaternion, proved (Action of a Quaternion … Uniqueness).
import type { Section } from './types';

const tex = String.raw;

/** Part 3's sections from "Action of a Quaternion" to "Uniqueness", in the lecture's order. */
export const actionSections: readonly Section[] = [
  {
    id: 'rotation-claim',
    title: 'The action of a quaternion',
    part: 'rotations',
    slides: ['Action of a Quaternion'],
    prose: [
      tex`Here is the claim the whole lecture builds to. Put a point $p$ into a quaternion sandwich, $p' = qpq^{-1}$. If $q = (k\cos\theta,\ k\vec v\sin\theta)$ with $\vec v$ a unit vector and $k \ne 0$, then $p'$ is $p$ rotated about the axis $\vec v$ by the angle $2\theta$.`,
      tex`Mind the $2\theta$: the angle inside $q$ is half the turn. To turn by $90^\circ$ about $z$ you need $q = (\cos 45^\circ, (0, 0, 1)\sin 45^\circ)$. The half comes from using $q$ twice, once on each side of $p$.`,
      tex`Try it in the scene: pick an axis and $\theta$, and watch $p$ swing round by twice that angle. The slides that follow prove the claim in small steps.`,
    ],
    formulas: [
      tex`p' = qpq^{-1}`,
      tex`q = (k\cos\theta,\ k\vec v\sin\theta), \quad \lVert \vec v \rVert = 1,\ k \ne 0 \quad\Longrightarrow\quad p' = p \text{ turned by } 2\theta \text{ about } \vec v`,
    ],
    scene: {
      id: 'action',
      title: 'The sandwich q p q⁻¹ turns p by 2θ about the axis v',
      about:
        'Drag the axis v and set θ: the sandwich qpq⁻¹ turns the point p about v by 2θ, and the proof’s picture splits p along v and across it.',
    },
    derivations: [],
    deck: {
      lead: tex`The sandwich $p' = qpq^{-1}$ with $q = (\cos\theta, \vec v\sin\theta)$ turns $p$ about the axis $\vec v$ by $2\theta$. In the scene, watch $p$ swing by twice the angle inside $q$.`,
    },
  },
  {
    id: 'lemmas-and-theorem',
    title: 'The action, proved: five lemmas and a theorem',
    part: 'rotations',
    slides: ['Lemma 1', 'Lemma 2', 'Lemma 3', 'Lemma 4', 'Lemma 5', 'Theorem'],
    prose: [
      tex`The proof first clears away the easy parts. Lemma 1: every unit quaternion can be written $(\cos\theta, \vec v\sin\theta)$ with $\vec v$ a unit vector. Take $\theta = \arccos w$; then $x^2 + y^2 + z^2 = 1 - w^2 = \sin^2\theta$, so dividing the vector part by $\sin\theta$ leaves length $1$. Lemma 2: scaling $q$ by any $s \ne 0$ changes nothing, because $s$ slides past everything and cancels against $s^{-1}$. Like homogeneous coordinates, quaternions only matter up to scale.`,
      tex`Lemma 3: a scalar is left alone, $qsq^{-1} = s$. Lemma 4: a vector stays a vector, because the scalar part of the sandwich is half of $p + p^*$, and that comes out $0$. Lemma 5 puts them together: the scalar part of a point passes through untouched and the vector part keeps its length. (Lemma 5 reuses the letter $\vec v$ for the image of $\vec u$; here we write $\vec u'$, since $\vec v$ is the axis.)`,
      tex`The Theorem collects the pieces: scale $q$ to unit length (Lemma 2), write it as $(\cos\theta, \vec v\sin\theta)$ (Lemma 1), set the scalar part of $p$ aside (Lemma 5), and all that is left is to show that the sandwich turns a unit vector $\vec u$ about $\vec v$ by $2\theta$. The next section does that.`,
      tex`One gap in Lemma 1: when $\sin\theta = 0$ the axis formula divides by zero. That happens only for $q = \pm 1$, the rotation that does nothing, and there any axis is as good as another.`,
    ],
    formulas: [
      tex`q = (\cos\theta,\ \vec v\sin\theta), \quad \theta = \arccos w, \quad \vec v = \frac{(x, y, z)}{\sin\theta} \ \ (\sin\theta \ne 0)`,
      tex`(sq)\,p\,(sq)^{-1} = s\,qpq^{-1}s^{-1} = ss^{-1}qpq^{-1} = qpq^{-1}, \quad s \ne 0`,
      tex`qsq^{-1} = sqq^{-1} = s`,
      tex`2p_w = p + p^* = q\vec uq^* + q\vec u^*q^* = q(\vec u + \vec u^*)q^* = q\,0\,q^* = 0`,
      tex`qpq^{-1} = q(w + \vec u)q^{-1} = w + \vec u', \qquad N(\vec u') = N(p') - w^2 = N(p) - w^2 = N(\vec u)`,
      tex`q = (k\cos\theta,\ k\vec v\sin\theta) \quad\Longrightarrow\quad q\,(w, \vec u)\,q^{-1} = (w,\ \vec u \text{ turned by } 2\theta \text{ about } \vec v)`,
    ],
    // The action scene again, beside these panels: each step lights the part of the picture it is about.
    scene: {
      id: 'action',
      title: 'The action scene again, kept beside the lemmas',
      about:
        'The action scene again, kept in view while you step the lemmas and the theorem: each step lights the part of the picture it talks about.',
    },
    derivations: ['lemma-1', 'lemma-2', 'lemma-3', 'lemma-4', 'lemma-5', 'theorem'],
    deck: {
      lead: tex`Five lemmas clear the easy parts: $q$ can be scaled to unit length, scalars pass through, and vectors stay vectors of the same length. The turn comes next.`,
      formula: 4,
    },
  },
  {
    id: 'proof-in-a-basis',
    title: 'The proof in a basis: the axis stays, the rest turns by 2θ',
    part: 'rotations',
    slides: [
      'Finding a Basis',
      'Action on \\vec{v}',
      'Action on \\vec{w}',
      'Interpretation',
      'Action in General',
    ],
    prose: [
      tex`To see the rotation, split $\vec u$ into the part along the axis and the part across it. $\vec w = \vec u - (\vec u \cdot \vec v)\vec v$ is what is left of $\vec u$ once its shadow on $\vec v$ is removed; normalize it, and $\vec n = \vec v \times \vec w$ completes a right-handed orthonormal basis $(\vec v, \vec w, \vec n)$. If $\vec u$ lies on the axis there is no $\vec w$, and nothing to prove: the axis stays put.`,
      tex`Now multiply out. The axis is fixed, $q\vec vq^{-1} = \vec v$, because $\vec v \times \vec v = \vec 0$ kills every term that could move it. The direction across the axis turns: $q\vec wq^{-1} = \cos 2\theta\,\vec w + \sin 2\theta\,\vec n$. The double angle arrives through $\cos^2\theta - \sin^2\theta = \cos 2\theta$ and $2\sin\theta\cos\theta = \sin 2\theta$, one factor of $\theta$ from each side of the sandwich.`,
      tex`The image $\vec w'$ is still perpendicular to $\vec v$, makes the angle $2\theta$ with $\vec w$, and leans towards $\vec n$ by $\sin 2\theta$: a turn by $2\theta$, anticlockwise seen from the tip of $\vec v$. The sandwich is linear in $\vec u$, so the whole vector goes along: the part on the axis stays, the part across it turns. Written out in general, that is Rodrigues' rotation formula. In the picture that stays at the top of the screen while you step the panels below, watch both parts of the point ($p$ in the scene): $(p\cdot\vec v)\vec v$ stays, $\vec w$ turns by $2\theta$, and each step lights the part it is about.`,
    ],
    formulas: [
      tex`\vec w = \frac{\vec u - (\vec u \cdot \vec v)\vec v}{\lVert \vec u - (\vec u \cdot \vec v)\vec v \rVert}, \qquad \vec n = \vec v \times \vec w`,
      tex`q\vec vq^{-1} = (0, \vec v)`,
      tex`q\vec wq^{-1} = (0,\ \cos 2\theta\,\vec w + \sin 2\theta\,\vec n)`,
      tex`\vec w' \cdot \vec v = 0, \qquad \vec w' \cdot \vec w = \cos 2\theta, \qquad \vec w' \cdot \vec n = \sin 2\theta`,
      tex`q\vec uq^{-1} = \cos 2\theta\,\vec u + \sin 2\theta\,(\vec v \times \vec u) + (1 - \cos 2\theta)(\vec v \cdot \vec u)\,\vec v`,
    ],
    // The action scene again, beside these panels: each step lights the part of the picture it is about.
    scene: {
      id: 'action',
      title: 'The action scene again, kept beside the proof',
      about:
        'The action scene again, kept in view while you step the proof: the part along v, w across it, the basis (v, ŵ, n̂) and the turn by 2θ light up as the steps reach them.',
    },
    derivations: ['finding-a-basis', 'action-on-v', 'action-on-w', 'interpretation'],
    deck: {
      lead: tex`Split $\vec u$ along the axis $\vec v$ and across it. The sandwich leaves the part along $\vec v$ fixed and turns the part across it by $2\theta$, one $\theta$ from each side.`,
      formula: 2,
    },
  },
  {
    id: 'uniqueness',
    title: 'Uniqueness, almost: q and −q',
    part: 'rotations',
    slides: ['Uniqueness'],
    prose: [
      tex`The slide says $(\cos\theta, \sin\theta\,\vec v)$ is the only unit quaternion for its rotation. Not quite: $-q$ gives the same rotation, because the two minus signs in $(-q)p(-q)^{-1}$ cancel (Lemma 2 with $s = -1$). Geometrically, $-q = (\cos(\theta + \pi), \vec v\sin(\theta + \pi))$ turns by $2\theta + 2\pi$, a full extra turn, which changes nothing. So the unit quaternions cover the rotations exactly twice.`,
      tex`Up to that sign, the rotation does fix the quaternion, and products behave: turning by $q_1$ and then by $q_2$ is the single rotation $q_2q_1$, since $q_2(q_1pq_1^{-1})q_2^{-1} = (q_2q_1)p(q_2q_1)^{-1}$, and $N(q_2q_1) = 1$. As with matrices, the later rotation is written on the left.`,
      tex`In the scene, flip $q$ to $-q$: the object does not move. The sign starts to matter when we interpolate: from $q_0$ to $q_1$ and from $q_0$ to $-q_1$ are two ways round, one short and one long (the short one ends at whichever of $\pm q_1$ has $q_0 \cdot q_1 \geq 0$).`,
    ],
    formulas: [
      tex`(-q)\,p\,(-q)^{-1} = qpq^{-1}`,
      tex`-q = \bigl(\cos(\theta + \pi),\ \vec v\sin(\theta + \pi)\bigr)`,
      tex`q_2(q_1pq_1^{-1})q_2^{-1} = (q_2q_1)\,p\,(q_2q_1)^{-1}, \qquad N(q_2q_1) = N(q_2)\,N(q_1) = 1`,
    ],
    scene: {
      id: 'q-and-minus-q',
      title: 'q and −q: one rotation, two quaternions',
      about:
        'Flip the quaternion q to −q and the aeroplane does not move: two unit quaternions give every rotation.',
    },
    derivations: ['minus-q'],
    deck: {
      lead: tex`Flip $q$ to $-q$ in the scene and the aeroplane does not move: the two signs cancel in the sandwich. Unit quaternions cover every rotation exactly twice.`,
    },
  },
  {
    id: 'the-belt-trick',
    title: 'The belt trick: one turn, and two',
    part: 'rotations',
    slides: ['Uniqueness'],
    prose: [
      tex`Hold one end of a belt fixed and turn the buckle once, by $360^\circ$, about the belt's length. The buckle is back where it began, yet the belt is twisted, and no way of moving the belt with the buckle held still takes the twist out. Turn it once more, to $720^\circ$, and now the belt can be untangled: the two twists undo each other as the belt swings round the buckle.`,
      tex`Quaternions keep exactly this count. Turning about $\vec n$ by $\alpha$ follows $q(\alpha) = (\cos\frac{\alpha}{2}, \vec n\sin\frac{\alpha}{2})$, so $360^\circ$ ends at $q = -1$ and $720^\circ$ at $q = +1$. The same rotation, two quaternions: the path has not come home in $S^3$ until it reaches $+1$. In the scene, each cross-section of the ribbon is drawn at the orientation the path had on its way, from $1$ at the fixed end to $q$ at the object.`,
    ],
    formulas: [
      tex`q(360^\circ) = (\cos 180^\circ,\ \vec n\sin 180^\circ) = -1, \qquad q(720^\circ) = (\cos 360^\circ,\ \vec n\sin 360^\circ) = +1`,
      tex`L_u(s) = q_{\vec n}(360^\circ s)\;q_{\vec m(u)}(360^\circ s), \qquad \vec m(0) = \vec n,\ \ \vec m(1) = -\vec n`,
    ],
    scene: {
      id: 'belt-trick',
      title: 'The belt trick: a ribbon from a fixed frame to the object',
      about:
        'A ribbon joins a fixed frame to the object, each of its cross-sections turned as the path went. After 360° it stays twisted whatever you do; after 720° it untangles.',
    },
    derivations: [],
    deck: {
      lead: tex`After a $360^\circ$ turn the object is back where it began, yet the ribbon stays twisted and $q = -1$. After $720^\circ$, at $q = +1$, the ribbon can be untangled.`,
    },
  },
  {
    id: 'ball-of-rotations',
    title: 'The ball of rotations: a loop you cannot shrink',
    part: 'rotations',
    slides: ['Uniqueness'],
    prose: [
      tex`Draw every rotation as one point: a turn by $\theta$ about the unit axis $\vec n$ is the point $\theta\vec n$, in a ball of radius $\pi$. The centre is no turn. A turn by $\pi$ about $\vec n$ and one by $\pi$ about $-\vec n$ are the same rotation, so the two ends of every diameter on the surface are one point.`,
      tex`A $360^\circ$ turn runs from the centre out to the surface, comes back in at the opposite point, and returns to the centre: a loop that crosses the surface once. However you slide it, it keeps an odd number of crossings, so it never shrinks to the centre. A $720^\circ$ turn crosses twice, and two crossings can be slid together until they cancel: that loop shrinks to a point, which is the belt untangling.`,
    ],
    formulas: [
      tex`q = \left(\cos\frac{\theta}{2},\ \vec n\sin\frac{\theta}{2}\right) \ \longmapsto\ \theta\vec n, \quad 0 \le \theta \le \pi, \qquad \pi\vec n \sim -\pi\vec n`,
    ],
    scene: {
      id: 'rotation-ball',
      title: 'The ball of rotations, where opposite points of the surface are one',
      about:
        'Every rotation as a point θn of a ball of radius π. Trace the path: a 360° turn jumps through the surface once and cannot be shrunk; a 720° turn can.',
    },
    derivations: [],
    deck: {
      lead: tex`Each turn is a point $\theta\vec n$ in a ball of radius $\pi$, opposite surface points glued together. A $360^\circ$ loop crosses the surface once and cannot shrink; a $720^\circ$ loop can.`,
    },
  },
  {
    id: 'quaternions-versus-matrices',
    title: 'Why quaternions: cheaper and steadier than matrices',
    part: 'rotations',
    slides: ['Uniqueness'],
    prose: [
      tex`The Uniqueness slide ends with a claim: quaternions interpolate more easily than matrices, and are more efficient and numerically stable. The counting is simple. A quaternion is $4$ numbers instead of $9$, and composing two rotations costs $16$ multiplications instead of $27$.`,
      tex`Stability is about drift. Multiply thousands of small rotations in floating point and both representations pick up rounding error. A drifted quaternion is a rotation again once you divide by its length, one square root. A drifted matrix stops being orthogonal, so it starts to shear and stretch the object, and repairing it takes a Gram–Schmidt pass.`,
      tex`It is not all one way: to rotate many points a matrix is cheaper ($9$ multiplications per point, against $15$ to $18$ for the best quaternion formula), so programs keep quaternions and convert to a matrix once per frame. That conversion comes next. The scene runs both side by side; in JavaScript the live times need not follow the operation counts, since call and memory costs matter as much.`,
    ],
    formulas: [
      tex`q_1q_2:\ 16 \text{ multiplications}, \qquad M_1M_2:\ 27 \text{ multiplications}`,
      tex`q \leftarrow \frac{q}{\sqrt{N(q)}} \quad\text{versus}\quad M \leftarrow \text{Gram--Schmidt}(M)`,
    ],
    scene: {
      id: 'why-quaternions',
      title: 'Quaternions against matrices: cost and drift',
      about:
        'Many small rotations composed as a quaternion and as a matrix, side by side: how far each drifts from a true rotation, and what each costs.',
    },
    derivations: [],
    deck: {
      lead: tex`A quaternion is $4$ numbers and composes in $16$ multiplications, a matrix $9$ and $27$. In the scene, compare how far each drifts: dividing by its length repairs the quaternion.`,
    },
  },
];
