// Debian's Chromium, headless, for the browser scripts (e2e, throttle, soak, sweep_time), set up
// for one of the page's two builds (web/build.sh; index.html picks one by the WebGPU adapter):
//   'webgl'  no WebGPU adapter (so the page loads its WebGL2 build), WebGL2 on SwiftShader (ANGLE);
//   'webgpu' SwiftShader's WebGPU adapter on SwiftShader's Vulkan (`--enable-unsafe-webgpu`).
//            Without `--use-vulkan=swiftshader --enable-features=Vulkan` (and with `--disable-gpu`)
//            a WebGPU canvas renders but never reaches the screenshots (white or transparent).
import { chromium } from 'playwright-core';

export function launchChromium(build = 'webgl') {
  if (!['webgpu', 'webgl'].includes(build)) throw new Error(`build "${build}": webgpu or webgl`);
  const gpu = build === 'webgpu'
    ? ['--enable-unsafe-webgpu', '--use-vulkan=swiftshader', '--enable-features=Vulkan']
    : ['--disable-gpu'];
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-dev-shm-usage', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader', ...gpu],
  });
}

/** The wgpu backend the app publishes (`data-gpu-backend`) when it runs the given build. */
export const backendOf = (build) => (build === 'webgpu' ? 'BrowserWebGpu' : 'Gl');

/** Chromium's answer to the page's build probe (index.html) where navigator.gpu has no adapter:
 *  expected, once per page, in the WebGL2 runs only. */
export const BUILD_PROBE_WARNING = /^No available adapters\.$/;
