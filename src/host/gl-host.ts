// The page's ONE WebGL context. Its canvas is never in the page: each scene has its own 2D canvas,
// and a draw renders the scene into the top-left corner of the shared drawing buffer (viewport and
// scissor), then copies that rectangle into the scene's canvas in the same task. This is the
// "equivalent" of three.js's multiple-elements approach: one context, yet a scene that scrolls needs
// no redraw and a scene that did not change is never drawn again.
import { PerspectiveCamera, WebGLRenderer, type Camera, type Scene } from 'three';
import { degToRad, radToDeg } from '../math/angles';
import { verticalFov } from './picture-aspect';

/** Why there is no WebGL, in words for the frame's message. */
export type GlFault = 'unavailable' | 'lost';

/** The shared renderer, and what the host asks of it. */
export interface GlHost {
  readonly renderer: WebGLRenderer;
  /** Renders `scene` through `camera` into `target` (a 2D canvas sized in device pixels). */
  draw(scene: Scene, camera: Camera, target: HTMLCanvasElement): void;
  /** Sets a perspective camera's aspect (three.js keeps it on the camera). */
  fitCamera(camera: Camera, width: number, height: number): void;
  /** The renderer's counts of live GPU objects. */
  memory(): { geometries: number; textures: number; programs: number };
  /**
   * Milliseconds spent so far copying drawn pictures into the scenes' canvases (for ?debug). The
   * copy reads the picture back, so it waits for the GPU to finish drawing it: in software WebGL,
   * most of a frame's raster happens inside it.
   */
  readonly copyMs: number;
  /** Calls `listener` when the context is lost ('lost') or restored (undefined). */
  onFault(listener: (fault: GlFault | undefined) => void): () => void;
  /** True while the context is lost. */
  readonly lost: boolean;
  dispose(): void;
}

/** Creates the shared renderer, or reports that this browser has no WebGL 2 (three.js needs it). */
export function createGlHost(): GlHost | GlFault {
  const canvas = document.createElement('canvas');
  // Probe on the canvas the renderer will use, so a failure creates no context and logs nothing,
  // and a success is the one context of the page.
  const context = canvas.getContext('webgl2', {
    alpha: true,
    antialias: true,
    premultipliedAlpha: true,
    preserveDrawingBuffer: false,
    powerPreference: 'default',
  });
  if (!context) return 'unavailable';
  let renderer: WebGLRenderer;
  try {
    renderer = new WebGLRenderer({ canvas, context, alpha: true, antialias: true });
  } catch {
    return 'unavailable';
  }
  renderer.setPixelRatio(1); // sizes below are device pixels already
  renderer.setClearColor(0x000000, 0);
  renderer.autoClear = true;

  let lost = false;
  const listeners = new Set<(fault: GlFault | undefined) => void>();
  const onLost = (event: Event) => {
    event.preventDefault(); // tells the browser we want the context back
    lost = true;
    listeners.forEach((l) => l('lost'));
  };
  const onRestored = () => {
    lost = false; // three.js re-creates its GL state itself; the host redraws every scene
    listeners.forEach((l) => l(undefined));
  };
  canvas.addEventListener('webglcontextlost', onLost);
  canvas.addEventListener('webglcontextrestored', onRestored);

  let bufferWidth = 0;
  let bufferHeight = 0;
  let copyMs = 0;

  return {
    renderer,
    get lost() {
      return lost;
    },
    draw(scene, camera, target) {
      const width = target.width;
      const height = target.height;
      if (lost || width === 0 || height === 0) return;
      if (width > bufferWidth || height > bufferHeight) {
        // Grow only: resizing the drawing buffer reallocates it.
        bufferWidth = Math.max(bufferWidth, width);
        bufferHeight = Math.max(bufferHeight, height);
        renderer.setSize(bufferWidth, bufferHeight, false);
      }
      // GL's origin is bottom-left: draw at (0, 0), then copy from the canvas's bottom rows.
      renderer.setViewport(0, 0, width, height);
      renderer.setScissor(0, 0, width, height);
      renderer.setScissorTest(true);
      renderer.render(scene, camera);
      const ctx = target.getContext('2d');
      if (!ctx) return;
      const start = performance.now();
      ctx.clearRect(0, 0, width, height);
      ctx.drawImage(canvas, 0, bufferHeight - height, width, height, 0, 0, width, height);
      copyMs += performance.now() - start;
    },
    get copyMs() {
      return copyMs;
    },
    fitCamera(camera, width, height) {
      if (camera instanceof PerspectiveCamera && height > 0) {
        // The scene's fov is for a 4:3 picture; a narrower picture widens it (picture-aspect.ts).
        const fov4x3 = (camera.userData.fov4x3 as number | undefined) ?? camera.fov;
        camera.userData.fov4x3 = fov4x3;
        camera.aspect = width / height;
        camera.fov = radToDeg(verticalFov(degToRad(fov4x3), camera.aspect));
        camera.updateProjectionMatrix();
      }
    },
    memory: () => ({
      geometries: renderer.info.memory.geometries,
      textures: renderer.info.memory.textures,
      programs: renderer.info.programs?.length ?? 0,
    }),
    onFault(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
    dispose() {
      canvas.removeEventListener('webglcontextlost', onLost);
      canvas.removeEventListener('webglcontextrestored', onRestored);
      listeners.clear();
      renderer.dispose();
    },
  };
}
