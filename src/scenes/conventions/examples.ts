// Pastes to try when the reader has none of their own: one per tool, each the same kind of text
// that tool prints or that its code writes. Most are 45° about the vertical, so that the only
// difference between them is how each tool writes it.

/** One example paste: what the menu says, and the text it puts in the box. */
export interface ExamplePaste {
  readonly id: string;
  readonly label: string;
  readonly text: string;
}

/** The examples, in the menu's order; the first is the box's text when the scene opens. */
export const EXAMPLES: readonly ExamplePaste[] = Object.freeze([
  {
    id: 'threejs-console',
    label: 'three.js, logged to the console',
    text: 'Quaternion {isQuaternion: true, _x: 0, _y: 0.3826834, _z: 0, _w: 0.9238795}',
  },
  {
    id: 'unity-log',
    label: 'Unity, Debug.Log(transform.rotation)',
    text: '(0.00000, 0.38268, 0.00000, 0.92388)',
  },
  {
    id: 'ros-echo',
    label: 'ROS, ros2 topic echo',
    text: 'orientation:\n  x: 0.0\n  y: 0.0\n  z: 0.3826834\n  w: 0.9238795',
  },
  {
    id: 'eigen',
    label: 'Eigen, C++',
    text: 'Eigen::Quaterniond q(0.9238795, 0.0, 0.3826834, 0.0);',
  },
  {
    id: 'scipy',
    label: 'SciPy, Rotation.as_quat()',
    text: 'array([0.        , 0.38268343, 0.        , 0.92387953])',
  },
  {
    id: 'matlab',
    label: 'MATLAB, a quaternion displayed',
    text: '0.92388 + 0i + 0.38268j + 0k',
  },
  {
    id: 'gltf',
    label: 'glTF, a node',
    text: '"rotation": [0, 0.3826834, 0, 0.9238795]',
  },
  {
    id: 'blender',
    label: 'Blender, printed',
    text: '<Quaternion (w=0.9239, x=0.0000, y=0.0000, z=0.3827)>',
  },
  {
    id: 'euler-threejs',
    label: 'three.js Euler angles',
    text: "new THREE.Euler(0, Math.PI / 4, 0, 'XYZ')",
  },
  {
    id: 'axis-angle',
    label: 'An axis and an angle',
    text: 'axis (0, 1, 0) angle 45°',
  },
  {
    id: 'matrix',
    label: 'A rotation matrix',
    text: '0.7071 0 0.7071\n0 1 0\n-0.7071 0 0.7071',
  },
  {
    id: 'not-unit',
    label: 'A quaternion that is not unit',
    text: 'new THREE.Quaternion(0, 0.7653668, 0, 1.847759)',
  },
]);
