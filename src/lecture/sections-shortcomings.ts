// Part 1 of the registry: "Shortcomings of other rotation methods" (Euler Angles … Great Circle Rotation).
import { degToRad } from '../math/angles';
import type { Section } from './types';

const tex = String.raw;

/** The sections of part 1, in the lecture's order ("Euler Angles" to "Great Circle Rotation"). */
export const shortcomingsSections: readonly Section[] = [
  {
    id: 'euler-angles',
    title: 'Euler angles and gimbal lock',
    part: 'shortcomings',
    slides: ['Euler Angles'],
    prose: [
      tex`The obvious way to describe an orientation is three angles: turn about the $x$ axis, then about $y$, then about $z$. Three numbers, three sliders, easy to read, and every orientation can be reached. So what goes wrong?`,
      tex`Gimbal lock. Set the middle angle to $\pm 90^\circ$ and the first axis is swung round until it lines up with the last one. Now two of the three sliders turn the object about the same axis: only the difference (or the sum) of the first and last angle still matters, and one direction of turning is simply gone. The slide calls the pair roll and yaw; which pair locks depends on the order, but it is always the first and the last.`,
      tex`Try it in the scene: put the middle angle at $90^\circ$ and drag the other two. They do the same thing. Near the lock a small turn of the object needs huge jumps in the angles, which is why interpolating the angles degenerates there.`,
    ],
    formulas: [
      tex`R(\alpha, \beta, \gamma) = R_z(\gamma)\,R_y(\beta)\,R_x(\alpha)`,
      tex`R(\alpha, 90^\circ, \gamma) = R_y(90^\circ)\,R_x(\alpha - \gamma), \qquad R(\alpha, -90^\circ, \gamma) = R_y(-90^\circ)\,R_x(\alpha + \gamma)`,
    ],
    scene: {
      id: 'gimbal-lock',
      title: 'Euler angles and gimbal lock',
      about:
        'An aeroplane turned by three Euler angles. Set the middle angle to 90° and the other two angles turn it about the same axis: one degree of freedom is lost.',
    },
    derivations: [],
    deck: {
      lead: tex`Set the middle angle to $90^\circ$ and the first and last angles turn the aeroplane about the same axis. That is gimbal lock: one degree of freedom is gone.`,
      // The demo starts near the lock (the gimbal scene's one store: yaw, pitch, roll), one drag from it.
      sceneStart: [{ pitch: degToRad(85) }],
    },
  },
  {
    id: 'cardan-angles',
    title: 'Cardan angles: the order matters',
    part: 'shortcomings',
    slides: ['Cardan Angles'],
    prose: [
      tex`Cardan angles fix the order once and for all: about $x$, then $y$, then $z$ (pitch, yaw and roll). The order has to be fixed because rotations do not commute: $30^\circ$ about $x$ followed by $30^\circ$ about $y$ lands somewhere else than the same two turns the other way round.`,
      tex`The slide's puzzle: a pitch of $180^\circ$ followed by a yaw of $180^\circ$ leaves the object exactly as one roll of $180^\circ$ would. Flip over the nose, then spin round the vertical, and you end up upside down, facing the way you started: rolled over. Two quite different triples, one orientation.`,
      tex`In the scene, set three angles, then switch the order while keeping the same three numbers, and watch the object land somewhere else.`,
    ],
    formulas: [
      tex`R_y(180^\circ)\,R_x(180^\circ) = \operatorname{diag}(-1, 1, -1)\operatorname{diag}(1, -1, -1) = \operatorname{diag}(-1, -1, 1) = R_z(180^\circ)`,
      tex`R_y(\beta)\,R_x(\alpha) \ne R_x(\alpha)\,R_y(\beta) \quad \text{in general}`,
    ],
    scene: {
      id: 'cardan-orders',
      title: 'The same three angles in different orders',
      about:
        'One aeroplane, the same three angles, applied in different orders. Switch the order and the aeroplane ends up in a different pose.',
    },
    derivations: [],
    deck: {
      lead: tex`Rotations do not commute: keep the same three angles, switch the order in the scene, and the aeroplane lands in a different pose.`,
      formula: 1,
    },
  },
  {
    id: 'keyframes',
    title: 'Keyframe interpolation',
    part: 'shortcomings',
    slides: ['Keyframe Interpolation'],
    prose: [
      tex`An animator sets two keyframes. Start: pitch, yaw and roll all $0$. End: pitch $180^\circ$, yaw $180^\circ$, roll $0$. The computer fills in the frames between by sliding each angle evenly, so an in-between frame sits at $(n, n, 0)$. What does the object do?`,
      tex`Look at the end pose first. By the previous slide it is simply a roll of $180^\circ$: one half-turn about the $z$ axis. The natural motion is a single steady turn about $z$, and that is exactly the path the quaternions give (a half-turn can go either way round; both ways are equally short).`,
      tex`The Euler path does something else. Halfway, at $(90^\circ, 90^\circ, 0)$, the object is turned $120^\circ$ about the tilted axis $(1, 1, -1)/\sqrt{3}$, nowhere near the steady turn's $90^\circ$ about $z$; with yaw in the middle of the order it even passes right through gimbal lock. It does not move away from the start steadily either: $42^\circ$ from it at $n = 30^\circ$, $83^\circ$ at $60^\circ$, $120^\circ$ at $90^\circ$. Its angular speed is steady on this path, $\sqrt{2}$ times slerp's, but about an axis that keeps moving, so it turns $255^\circ$ in all where slerp turns $180^\circ$. Play both paths in the scene and watch the Euler one wander off and come back; the gimbal-lock preset shows a speed that really varies.`,
    ],
    formulas: [
      tex`(0, 0, 0) \;\longrightarrow\; (180^\circ, 180^\circ, 0) = (0, 0, 180^\circ)`,
      tex`\text{Euler angles: } (n, n, 0), \quad 0 \le n \le 180^\circ`,
      tex`\text{quaternion: } q(t) = \bigl(\cos(90^\circ t),\ (0, 0, -1)\sin(90^\circ t)\bigr), \quad 0 \le t \le 1`,
    ],
    scene: {
      id: 'keyframe-interpolation',
      title: 'Interpolating the keyframes: Euler angles against one quaternion turn',
      about:
        'Two keyframes, joined two ways: by sliding the three Euler angles, and by one steady quaternion turn. Scrub the timeline and compare the paths and the speeds.',
    },
    derivations: [],
    deck: {
      lead: tex`Both paths end at one half-turn about $z$: in the scene, the quaternion path gets there by one steady turn, while the Euler-angle path wanders off and back.`,
    },
  },
  {
    id: 'cardan-interpolation',
    title: 'Cardan interpolation: many names for one pose',
    part: 'shortcomings',
    slides: ['Cardan Interpolation'],
    prose: [
      tex`The trouble has a simple root: Cardan angles are not unique. Every orientation has at least two triples, $(\alpha, \beta, \gamma)$ and $(\alpha + 180^\circ, 180^\circ - \beta, \gamma + 180^\circ)$, and at gimbal lock it has infinitely many.`,
      tex`Interpolating angles interpolates the names, not the orientations. Two poses that are almost the same can have names far apart, and then the frames between take a long detour. The simplest case: a yaw from $179^\circ$ to $-179^\circ$ is a $2^\circ$ turn, but sliding the angle goes through $0^\circ$ and turns $358^\circ$ the long way round. The keyframe scene above shows a worse one.`,
      tex`This is what the rest of the lecture fixes: a description with just two names per orientation ($q$ and $-q$, see Uniqueness), where the straight path between two poses is easy to compute.`,
    ],
    formulas: [
      tex`R(\alpha, \beta, \gamma) = R(\alpha + 180^\circ,\ 180^\circ - \beta,\ \gamma + 180^\circ)`,
      tex`R(\alpha, 90^\circ, \gamma) = R(\alpha + \delta,\ 90^\circ,\ \gamma + \delta) \quad \text{for every } \delta`,
    ],
    derivations: [],
    deck: {
      lead: tex`Every orientation has at least two triples of Cardan angles. Interpolating the angles interpolates these names, not the poses, so two nearby poses can be joined by a long detour.`,
    },
  },
  {
    id: 'great-circle-rotation',
    title: 'Great circle rotation',
    part: 'shortcomings',
    slides: ['Great Circle Rotation'],
    prose: [
      tex`Another idea: describe a rotation by where it sends one direction. A point $\vec u$ on the unit sphere should move to $\vec v$. The shortest way runs along the great circle through both: the circle whose plane passes through the centre and cuts the sphere in half.`,
      tex`To do it, build an orthonormal basis from the two vectors. $\vec n = \vec u \times \vec v$, normalized, is the axis, square to the circle's plane, and $\vec w = \vec v \times \vec n$ completes the basis. Change to that basis and rotate about $\vec n$ by the angle between $\vec u$ and $\vec v$. When $\vec v = -\vec u$ the cross product vanishes, and any axis perpendicular to $\vec u$ will do.`,
      tex`The catch is the slide's last question. Two directions pin down only two of a rotation's three degrees of freedom: the twist about $\vec v$ itself is left out, so there is no way to roll at the same time. Drag the target in the scene: the object swings along the circle, but nothing asks for a roll on the way.`,
    ],
    formulas: [
      tex`\vec n = \frac{\vec u \times \vec v}{\lVert \vec u \times \vec v \rVert}, \qquad \vec w = \vec v \times \vec n`,
      tex`\varphi = \operatorname{atan2}\bigl(\lVert \vec u \times \vec v \rVert,\ \vec u \cdot \vec v\bigr)`,
    ],
    scene: {
      id: 'great-circle',
      title: 'Turning one direction onto another along a great circle',
      about:
        'Drag u and v on a sphere: u turns onto v along the great circle, about n = u × v. A roll slider shows what two directions cannot fix.',
    },
    derivations: [],
    deck: {
      lead: tex`Drag $\vec v$ and the object swings along the great circle about $\vec u \times \vec v$. Two directions fix only two of three degrees of freedom: the roll about $\vec v$ is left open.`,
    },
  },
];
