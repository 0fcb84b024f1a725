// Frees the GPU objects of a three.js graph: every geometry, material and texture in it.
// three.js never frees these by itself (STYLE: "geometry, material and texture each get dispose()").
import type { Material, Object3D, Texture } from 'three';

/** True for a three.js texture (duck-typed, as three.js itself does). */
const isTexture = (value: unknown): value is Texture =>
  typeof value === 'object' &&
  value !== null &&
  (value as { isTexture?: boolean }).isTexture === true;

/** Disposes a material and every texture it references (maps, env maps, uniforms). */
export function disposeMaterial(material: Material): void {
  for (const value of Object.values(material)) {
    if (isTexture(value)) value.dispose();
  }
  const uniforms = (material as { uniforms?: Record<string, { value?: unknown }> }).uniforms;
  if (uniforms) {
    for (const u of Object.values(uniforms)) if (isTexture(u.value)) u.value.dispose();
  }
  material.dispose();
}

/** Disposes every geometry, material and texture under `root` (root included), and its background. */
export function disposeObjectTree(root: Object3D): void {
  root.traverse((object) => {
    const node = object as Object3D & {
      geometry?: { dispose(): void };
      material?: Material | Material[];
    };
    node.geometry?.dispose();
    const material = node.material;
    if (Array.isArray(material)) material.forEach(disposeMaterial);
    else if (material) disposeMaterial(material);
  });
  const scene = root as Object3D & { background?: unknown; environment?: unknown };
  if (isTexture(scene.background)) scene.background.dispose();
  if (isTexture(scene.environment)) scene.environment.dispose();
}
