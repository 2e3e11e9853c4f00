// Screenshot Rerun's web viewer in headless Chromium, to check that `rerun --web-viewer`
// shows a recording. Start the viewer first, then run this script:
//
//   rerun --web-viewer bounce.rrd &        # pip install rerun-sdk==0.36.3
//   npm install playwright-core@1.64.1     # once; Chromium itself: apt-get install chromium
//   node scripts/web_viewer_shot.js web-viewer.png
//
// Headless Chromium has no GPU: it renders WebGL 2 through SwiftShader. The viewer's WebGPU
// path fails there (a 32 MiB buffer is too large for SwiftShader), so the page is opened with
// `renderer=webgl`; a browser on a desktop needs neither.
const { chromium } = require('playwright-core');

(async () => {
  const out = process.argv[2] || 'web-viewer.png';
  const url =
    process.argv[3] ||
    'http://127.0.0.1:9090/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A9876%2Fproxy&renderer=webgl';
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: [
      '--no-sandbox', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--disable-quic',
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
      '--disable-features=WebGPU',
    ],
  });
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.goto(url, { waitUntil: 'load', timeout: 60000 });
  // The 42 MB wasm bundle compiles, then the recording streams in and the toasts fade.
  await page.waitForTimeout(60000);
  await page.screenshot({ path: out });
  console.log(out);
  await browser.close();
})();
