// The flags for headless Chromium on a machine with no network and no GPU (WebGL via SwiftShader):
// the build takes the scenes' posters with them (posters.ts), and the browser tests run with them.
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-dev-shm-usage',
];
