// Part 2 of the registry: "Quaternion operations" (Quaternions … Norm & Inverse).
import type { Section } from './types';

const tex = String.raw;

/** The sections of part 2, in the lecture's order ("Quaternions" to "Norm & Inverse"). */
export const operationsSections: readonly Section[] = [
  {
    id: 'complex-numbers',
    title: 'Starting from complex numbers',
    part: 'operations',
    slides: ['Quaternions', 'Complex Operations'],
    prose: [
      tex`Quaternions grow out of complex numbers, so start there: $a + bi$, with real part $a$, imaginary part $b$, and one rule, $i^2 = -1$. The slide calls quaternions homogeneous rotation coordinates: like a homogeneous point, a quaternion and any non-zero multiple of it mean the same rotation (that is Lemma 2, later).`,
      tex`Adding works part by part. Multiplying is ordinary algebra: expand the brackets, then replace $i^2$ by $-1$. Step through the derivation and watch the $b_1b_2i^2$ term move into the real part with its sign flipped.`,
      tex`Conjugation flips the sign of the imaginary part, and a number times its conjugate is always real and never negative: $a^2 + b^2$, its squared length. Keep an eye on this fact. Asking for it in more dimensions is what forces the fourth coordinate.`,
    ],
    formulas: [
      tex`i^2 = -1`,
      tex`(a_1 + b_1i) + (a_2 + b_2i) = (a_1 + a_2) + (b_1 + b_2)i`,
      tex`(a_1 + b_1i)(a_2 + b_2i) = (a_1a_2 - b_1b_2) + (a_1b_2 + b_1a_2)i`,
      tex`(a + bi)^* = a - bi, \qquad (a + bi)(a + bi)^* = a^2 + b^2`,
    ],
    derivations: ['complex-multiplication', 'complex-conjugation'],
    deck: {
      lead: tex`Complex numbers add part by part and multiply by expanding with $i^2 = -1$. A number times its conjugate is $a^2 + b^2$, its squared length: the property quaternions must keep.`,
      formula: 3,
    },
  },
  {
    id: 'complex-numbers-as-points',
    title: 'Complex numbers as points: adding moves, multiplying turns',
    part: 'operations',
    slides: [
      'Spatial Interpretation',
      'Spatial Addition',
      'Polar Multiplication',
      'Polar Multiplication',
      'What about Theta?',
      'Geometric Interpretation',
    ],
    prose: [
      tex`Read $a + bi$ as the point $(a, b)$. Then it also has polar coordinates: a length $r = \sqrt{a^2 + b^2} = \sqrt{pp^*}$ and an angle $\theta$ measured from the positive real axis. Adding two numbers adds their coordinates, which is translation: the arrows join head to tail.`,
      tex`Multiplying is the surprise. Grind through the algebra and the lengths multiply, $r_3 = r_1r_2$, while the angles add, $\theta_3 = \theta_1 + \theta_2$. So multiplying by $p$ scales by $r$ and rotates by $\theta$; multiplying by $i$, of length $1$ and angle $90^\circ$, is a quarter turn.`,
      tex`The slide finds the angle with $\arctan(b/a)$, which only sees the right half of the plane and divides by zero on the imaginary axis. The angle that always works is $\operatorname{atan2}(b, a)$, and then the sum rule holds up to whole turns of $2\pi$. Drag $p_1$ and $p_2$ in the scene, and put one in the left half-plane, where $\arctan(b/a)$ would point the wrong way.`,
      tex`Hold on to this picture: a complex number of length $1$ is a rotation of the plane. Quaternions do the same for space, with one twist: there the angle in the formula is half the turn.`,
    ],
    formulas: [
      tex`p = (a, b) = a + bi = (r, \theta)`,
      tex`r = \sqrt{a^2 + b^2} = \sqrt{pp^*}, \qquad \theta = \operatorname{atan2}(b, a)`,
      tex`p_1 + p_2 = (a_1 + a_2) + (b_1 + b_2)i`,
      tex`r_3 = \sqrt{(a_1a_2 - b_1b_2)^2 + (a_1b_2 + b_1a_2)^2} = \sqrt{(a_1^2 + b_1^2)(a_2^2 + b_2^2)} = r_1r_2`,
      tex`\theta_3 \equiv \theta_1 + \theta_2 \pmod{2\pi}`,
      tex`p_1p_2 = r_1r_2\bigl(\cos(\theta_1 + \theta_2) + i\sin(\theta_1 + \theta_2)\bigr)`,
    ],
    scene: {
      id: 'complex-plane',
      title: 'The complex plane: adding translates, multiplying scales and rotates',
      about:
        'Two complex numbers as points in the plane. Drag them: their sum is translation, their product multiplies the lengths and adds the angles.',
    },
    derivations: ['polar-multiplication', 'what-about-theta'],
    deck: {
      lead: tex`Multiplying complex numbers multiplies their lengths and adds their angles, so a number of length $1$ is a rotation of the plane. Drag $p_1$ and $p_2$ and watch the product turn.`,
      formula: 5,
    },
  },
  {
    id: 'from-three-to-four',
    title: 'Why three coordinates fail and four work',
    part: 'operations',
    slides: ['Extending to 3-D', 'The Fourth Coordinate', 'With Quaternions'],
    prose: [
      tex`For space, the natural first guess is one more imaginary unit: $a + bi + cj$ with $i^2 = j^2 = -1$. Test it on the property we want, that a number times its conjugate is its squared length. Expand $(a + bi + cj)(a - bi - cj)$ and nearly everything works out to $a^2 + b^2 + c^2$, except a leftover $-bc\,(ij + ji)$.`,
      tex`For that to vanish we need $ji = -ij$. But then what is $ij$? No three-coordinate number system can hold it (a theorem of Frobenius), so Hamilton made it a new unit, $k = ij$, and in 1843 carved the rules into a Dublin bridge. Its relatives follow: $jk = i$ and $ki = j$, and swapping any pair flips the sign.`,
      tex`With four coordinates, $a + bi + cj + dk$, every cross term meets its opposite and cancels: $qq^* = a^2 + b^2 + c^2 + d^2$. In the scene, switch between three and four coordinates and watch which terms survive.`,
    ],
    formulas: [
      tex`(a + bi + cj)(a - bi - cj) = a^2 + b^2 + c^2 - bc\,(ij + ji)`,
      tex`ij = k = -ji, \qquad jk = i = -kj, \qquad ki = j = -ik`,
      tex`i^2 = j^2 = k^2 = ijk = -1`,
      tex`(a + bi + cj + dk)(a - bi - cj - dk) = a^2 + b^2 + c^2 + d^2`,
    ],
    scene: {
      id: 'three-vs-four',
      title: 'Three coordinates leave a cross term; four cancel it',
      about:
        'Multiply a number by its conjugate with three coordinates, then with four. With three a cross term is left over; with four every cross term cancels.',
    },
    derivations: ['extending-to-3d', 'fourth-coordinate', 'with-quaternions'],
    deck: {
      lead: tex`With three coordinates, $qq^*$ keeps a cross term $-bc\,(ij + ji)$; switch to four in the scene and every cross term cancels. That needs $ji = -ij$, with $k = ij$ as the new unit.`,
      formula: 1,
    },
  },
  {
    id: 'quaternion-operations',
    title: 'Adding and multiplying quaternions',
    part: 'operations',
    slides: ['Quaternion Operations', 'Geometric Interpretation'],
    prose: [
      tex`Quaternions add component by component, like vectors in four dimensions. They multiply by expanding all sixteen products of $a_1 + b_1i + c_1j + d_1k$ with $a_2 + b_2i + c_2j + d_2k$ and applying the rules for $i$, $j$ and $k$; four terms land in each component.`,
      tex`The units $i$, $j$, $k$ are not like $1$: the rules cycle them, $i \to j \to k \to i$, just as a turn about the diagonal cycles the axes $x \to y \to z$ (the $i$, $j$, $k$ scene above turns it for you). That is the first hint that quaternions know about rotations in 3-D. So we split $q = (w, x, y, z)$ into its scalar part $w$ and its vector part $(x, y, z)$.`,
      tex`Order matters: $ij = k$ but $ji = -k$. Type two quaternions into the calculator, multiply them both ways round, and compare.`,
    ],
    formulas: [
      tex`q_1 + q_2 = (a_1 + a_2) + (b_1 + b_2)i + (c_1 + c_2)j + (d_1 + d_2)k`,
      tex`\begin{aligned} q_1q_2 &= (a_1a_2 - b_1b_2 - c_1c_2 - d_1d_2) \\ &\quad + (a_1b_2 + b_1a_2 + c_1d_2 - d_1c_2)\,i \\ &\quad + (a_1c_2 - b_1d_2 + c_1a_2 + d_1b_2)\,j \\ &\quad + (a_1d_2 + b_1c_2 - c_1b_2 + d_1a_2)\,k \end{aligned}`,
      tex`q = w + xi + yj + zk = (w, x, y, z) = (w, \vec v)`,
    ],
    scene: {
      id: 'quaternion-calculator',
      title: 'A quaternion calculator',
      about:
        'Type two quaternions, as numbers, as axis and angle, or as 1, i, j, k, and see their sum, both products, conjugates, norms and inverses: pq and qp differ.',
    },
    derivations: ['quaternion-multiplication'],
    deck: {
      lead: tex`Quaternions $w + xi + yj + zk$ add component by component and multiply by the rules for $i$, $j$ and $k$. Order matters: in the calculator, $pq$ and $qp$ differ.`,
      formula: 2,
    },
  },
  {
    id: 'notation-and-properties',
    title: 'Notation, properties and conjugation',
    part: 'operations',
    slides: ['Notation', 'Properties', 'Conjugation'],
    prose: [
      tex`The notation does double duty. A scalar $s$ is the quaternion $(s, \vec 0)$ and a vector $\vec v$ is the pure quaternion $(0, \vec v)$, so one formula can mix numbers, vectors and quaternions freely.`,
      tex`Scalars commute with everything, and multiplication is associative and distributes over addition, so most habits from algebra still hold. One does not: $pq$ and $qp$ differ in general. What the slide calls anti-commutativity is really the rule for conjugating a product, $(pq)^* = q^*p^*$, order reversed, like transposing a product of matrices.`,
      tex`Conjugation negates the vector part. Adding a quaternion to its conjugate cancels the vector and doubles the scalar, $q + q^* = 2w$: a neat way to pick out the scalar part, and Lemma 4 uses it.`,
    ],
    formulas: [
      tex`s = (s, \vec 0) = (s, 0, 0, 0), \qquad \vec v = (0, \vec v) = (0, x, y, z), \qquad q = (w, \vec v) = (w, x, y, z)`,
      tex`sq = qs = (sw, s\vec v)`,
      tex`(pq)r = p(qr), \qquad p(q + r) = pq + pr`,
      tex`pq \ne qp \ \text{in general, e.g. } ij = k,\ ji = -k`,
      tex`(w, x, y, z)^* = (w, -x, -y, -z), \qquad (w, \vec v)^* = (w, -\vec v), \qquad (pq)^* = q^*p^*`,
      tex`(w, \vec v) + (w, \vec v)^* = (2w, \vec 0)`,
    ],
    derivations: ['quaternion-properties'],
    deck: {
      lead: tex`Quaternion algebra keeps most habits: associativity, distributivity, scalars that commute. It loses one, $pq \ne qp$ in general, and conjugating a product reverses the order, $(pq)^* = q^*p^*$.`,
      formula: 3,
    },
  },
  {
    id: 'products-of-vectors',
    title: 'Vector multiplication: dot and cross in one product',
    part: 'operations',
    slides: ['Vector Multiplication', 'More Multiplication'],
    prose: [
      tex`Multiply two pure quaternions and something lovely falls out: the scalar part is minus the dot product and the vector part is the cross product, $\vec v_1\vec v_2 = (-\vec v_1 \cdot \vec v_2,\ \vec v_1 \times \vec v_2)$. Both familiar vector products, in one.`,
      tex`Split any quaternion into scalar plus vector, multiply out, and you get the compact rule the rest of the lecture uses: $q_1q_2 = (w_1w_2 - \vec v_1 \cdot \vec v_2,\ \vec v_1 \times \vec v_2 + w_1\vec v_2 + w_2\vec v_1)$. Only the cross product cares about order, so $q_1q_2 = q_2q_1$ exactly when the vector parts are parallel.`,
      tex`The slide's middle lines have sign and index slips (see the note); its last line is right. Step through the derivation with your own numbers, then switch to the slide's version and watch it fail.`,
    ],
    formulas: [
      tex`\vec v_1\vec v_2 = (-x_1x_2 - y_1y_2 - z_1z_2) + (y_1z_2 - z_1y_2)\,i + (z_1x_2 - x_1z_2)\,j + (x_1y_2 - y_1x_2)\,k`,
      tex`\vec v_1\vec v_2 = (-\vec v_1 \cdot \vec v_2,\ \vec v_1 \times \vec v_2)`,
      tex`q_1q_2 = (w_1w_2 - \vec v_1 \cdot \vec v_2,\ \vec v_1 \times \vec v_2 + w_1\vec v_2 + w_2\vec v_1)`,
    ],
    derivations: ['vector-multiplication', 'more-multiplication'],
    deck: {
      lead: tex`Multiplying two pure quaternions gives both vector products at once: minus the dot product as the scalar part, the cross product as the vector part.`,
      formula: 1,
    },
  },
  {
    id: 'norm-inverse',
    title: 'Norm and inverse',
    part: 'operations',
    slides: ['Norm & Inverse'],
    prose: [
      tex`The lecture's norm $N(q) = qq^*$ is the squared length $w^2 + x^2 + y^2 + z^2$, the same whichever side the conjugate sits on. Careful with names: many books call the length $\lVert q \rVert = \sqrt{N(q)}$ the norm.`,
      tex`$N$ is multiplicative, $N(pq) = N(p)N(q)$, so a product of unit quaternions is again a unit quaternion: in exact arithmetic, rotations composed with quaternions never leave the unit sphere.`,
      tex`Dividing the conjugate by the norm gives the inverse, $q^{-1} = q^*/N(q)$, for every $q \ne 0$. For a unit quaternion the inverse is just the conjugate, a sign flip with no division at all, one reason rotations use unit quaternions.`,
    ],
    formulas: [
      tex`N(q) = qq^* = q^*q = w^2 + x^2 + y^2 + z^2 = w^2 + \vec v \cdot \vec v`,
      tex`N(pq) = N(p)\,N(q), \qquad N(q^*) = N(q)`,
      tex`q^{-1} = \frac{q^*}{N(q)}, \qquad qq^{-1} = \frac{qq^*}{N(q)} = \frac{N(q)}{N(q)} = 1`,
    ],
    derivations: ['norm-and-inverse'],
    deck: {
      lead: tex`Dividing the conjugate by the norm $N(q) = qq^*$ gives the inverse of every $q \ne 0$. For a unit quaternion the inverse is just the conjugate, one reason rotations use unit quaternions.`,
      formula: 2,
    },
  },
];
