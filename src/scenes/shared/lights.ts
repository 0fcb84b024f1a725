// The one way a scene is lit: light from the sky (white above, grey-blue below) and one sun.
import { DirectionalLight, HemisphereLight, Scene } from 'three';
import type { Vec3 } from '../../math/vec3';

/** A new scene lit from the sky at `skyIntensity` and by one white sun at `sun` (every 3D scene). */
export function litScene(sun: Vec3, sunIntensity: number, skyIntensity = 2.2): Scene {
  const scene = new Scene();
  scene.add(new HemisphereLight(0xffffff, 0x8090a0, skyIntensity));
  const light = new DirectionalLight(0xffffff, sunIntensity);
  light.position.set(sun.x, sun.y, sun.z);
  scene.add(light);
  return scene;
}
