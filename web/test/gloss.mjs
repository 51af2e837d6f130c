// Browser check of the glossy materials path and the phone framing, driven by
// crates/cli/tests/serve_web.rs (`browser_chrome_sphere_fps_and_phone`, which
// states and asserts the margins). One server, one browser:
//
// 1. starts `probelight serve CHROME.prt --port 0 …` (a scene with glTF
//    materials: the page draws MeshStandardMaterials lit by ProbelightLighting);
// 2. desktop page (480×360, pixel ratio 1, a fixed camera): waits for an
//    environment built from a lamp-on probe image, then reads the canvas and
//    the object mask and reports the lamp's reflection: the centroid of the
//    object's pixels whose R − B exceeds half the largest R − B there (the
//    lamp is (20, 9, 2), the sun and the sky are white or blue), with the
//    environment's frame index for the native renderer's reference;
// 3. on the same page, the traffic over a window (probe image bodies and
//    frame messages, bytes/s), then the frame rate in alternating windows
//    with environment updates on and off (`setEnvironmentUpdates`), how
//    many updates fell in the "on" windows, three's GPU object counts before
//    and after, and the cost of an update against a frame (`updateCost`);
// 4. Pixel 7 emulation (playwright's device: 412×839 CSS px at 2.625, touch):
//    the pixel ratio, the object's box against the canvas, the camera
//    distance before and after a two-finger pinch (CDP touch events) and the
//    camera's move under a one-finger drag.
//
// Input: one JSON argument {bin, prt, serveArgs, lampFrames, len, query,
// timeoutMs, fpsWindowMs, trafficWindowMs}; output `RESULT key numbers…` lines.

import { chromium, devices } from "playwright-core";
import { startServer } from "./serve.mjs";

const cfg = JSON.parse(process.argv[2]);
const deadline = Date.now() + cfg.timeoutMs;
const log = (...a) => console.error("[gloss]", ...a);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const results = {};

function remaining(what) {
  const left = deadline - Date.now();
  if (left <= 0) throw new Error(`timed out ${what}`);
  return left;
}

async function until(page, what, pred, intervalMs = 100) {
  for (;;) {
    const v = await page.evaluate(() => window.probelight?.view());
    if (v && pred(v)) return v;
    remaining(`waiting for ${what} (${JSON.stringify(v)})`);
    await sleep(intervalMs);
  }
}

/** In the page: the lamp's reflection on the object (see the header). */
function lampSpot() {
  const { width: w, height: h, colour, mask } = window.probelight.capture();
  let best = 0;
  for (let p = 0; p < w * h; p++) if (mask[4 * p] > 250) best = Math.max(best, colour[4 * p] - colour[4 * p + 2]);
  let n = 0;
  let sx = 0;
  let sy = 0;
  let covered = 0;
  for (let p = 0; p < w * h; p++) {
    if (mask[4 * p] <= 250) continue;
    covered++;
    if (colour[4 * p] - colour[4 * p + 2] > 0.5 * best) {
      n++;
      sx += p % w;
      sy += h - 1 - Math.floor(p / w);
    }
  }
  return { x: n > 0 ? sx / n : -1, y: n > 0 ? sy / n : -1, pixels: n, best, covered, width: w, height: h };
}

/** Waits for an environment built from a lamp-on image; the lamp's reflection then. */
async function lampAt(page, consoleLines) {
  // the environment's frame and the canvas read in one evaluation: no image lands between them
  for (;;) {
    const got = await page.evaluate(
      ([src, frames, len]) => {
        const f = window.probelight.view().environmentFrame;
        if (f === null || !frames.includes(f % len)) return { frame: f, spot: null };
        return { frame: f, spot: (0, eval)(`(${src})`)() };
      },
      [lampSpot.toString(), cfg.lampFrames, cfg.len],
    );
    if (got.spot !== null) return { spot: got.spot, envFrame: got.frame };
    remaining(`waiting for a lamp-on environment (last ${got.frame}; console: ${consoleLines.join(" | ")})`);
    await sleep(50);
  }
}

/** In the page: requestAnimationFrame callbacks per second over `ms`. */
function frameRate(ms) {
  return new Promise((resolve) => {
    let frames = 0;
    const t0 = performance.now();
    const tick = (t) => {
      frames++;
      if (t - t0 < ms) requestAnimationFrame(tick);
      else resolve((1000 * frames) / (t - t0));
    };
    requestAnimationFrame(tick);
  });
}

const chromeArgs = ["--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-gpu", "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync"];
let server = null;
let browser = null;
try {
  server = await startServer(cfg.bin, ["serve", cfg.prt, "--port", "0", ...cfg.serveArgs], Math.min(60000, remaining("starting the server")), log);
  browser = await chromium.launch({ executablePath: "/usr/bin/chromium", headless: true, args: chromeArgs });
  const consoleLines = [];

  // 2. the chrome sphere at a fixed camera
  const desk = await browser.newContext({ viewport: { width: 480, height: 360 }, deviceScaleFactor: 1 });
  const page = await desk.newPage();
  page.on("console", (m) => consoleLines.push(`${m.type()}: ${m.text()}`));
  page.on("pageerror", (e) => consoleLines.push(`pageerror: ${e.message}`));
  await page.goto(`${server.url}?${cfg.query}`, { timeout: remaining("loading the page") });
  await until(page, "the materials and a first environment", (v) => v.materials && v.environmentUpdates > 0 && v.frameIndex !== null);
  const { spot, envFrame } = await lampAt(page, consoleLines);
  log("lamp spot", JSON.stringify(spot), "environment frame", envFrame);
  results.environment_frame = [envFrame];
  results.web_spot = [spot.x, spot.y, spot.pixels, spot.best, spot.covered, spot.width, spot.height];

  // 3. traffic, then the frame rate with and without environment updates
  const a = await page.evaluate(() => ({ ...window.probelight.view(), t: performance.now() }));
  await sleep(cfg.trafficWindowMs);
  const b = await page.evaluate(() => ({ ...window.probelight.view(), t: performance.now() }));
  const seconds = (b.t - a.t) / 1000;
  results.traffic = [(b.probeBytes - a.probeBytes) / seconds, (b.frameBytes - a.frameBytes) / seconds, (b.probeImages - a.probeImages) / seconds, seconds];
  const fps = { on: [], off: [] };
  let updatesOn = 0;
  const gpu0 = (await page.evaluate(() => window.probelight.view())).gpu;
  for (const mode of ["on", "off", "on", "off", "on", "off", "on", "off"]) {
    await page.evaluate((on) => window.probelight.setEnvironmentUpdates(on), mode === "on");
    const u0 = (await page.evaluate(() => window.probelight.view())).environmentUpdates;
    fps[mode].push(await page.evaluate(frameRate, cfg.fpsWindowMs));
    const u1 = (await page.evaluate(() => window.probelight.view())).environmentUpdates;
    if (mode === "on") updatesOn += u1 - u0;
  }
  const gpu1 = (await page.evaluate(() => window.probelight.view())).gpu;
  results.gpu_objects = [...gpu0, ...gpu1];
  results.fps = [fps.on.reduce((x, y) => x + y) / fps.on.length, fps.off.reduce((x, y) => x + y) / fps.off.length, updatesOn];
  log("fps", JSON.stringify(fps), "updates in the on windows", updatesOn);
  // each update and frame finished on the GPU, back to back (the least of three rounds of three)
  const costs = [];
  for (let k = 0; k < 3; k++) costs.push(await page.evaluate(() => window.probelight.updateCost(3)));
  results.update_cost = [Math.min(...costs.map((c) => c.updateMs)), Math.min(...costs.map((c) => c.frameMs))];
  // the PRT shader's glossy term on the same sphere (material=prt)
  const prt = await desk.newPage();
  prt.on("pageerror", (e) => consoleLines.push(`pageerror: ${e.message}`));
  await prt.goto(`${server.url}?material=prt&${cfg.query}`, { timeout: remaining("loading the PRT page") });
  await until(prt, "the PRT page's environment", (v) => v.materials && v.environmentUpdates > 0 && v.frameIndex !== null);
  const p = await lampAt(prt, consoleLines);
  results.prt_environment_frame = [p.envFrame];
  results.prt_spot = [p.spot.x, p.spot.y, p.spot.pixels, p.spot.best, p.spot.covered, p.spot.width, p.spot.height];
  log("PRT lamp spot", JSON.stringify(p.spot), "environment frame", p.envFrame);
  await desk.close();

  // 4. the phone
  const phone = await browser.newContext({ ...devices["Pixel 7"] });
  const p2 = await phone.newPage();
  p2.on("pageerror", (e) => consoleLines.push(`pageerror: ${e.message}`));
  await p2.goto(server.url, { timeout: remaining("loading the phone page") });
  await until(p2, "the phone page's scene", (v) => v.materials && v.frameIndex !== null && v.environmentUpdates > 0);
  const m = await p2.evaluate(() => window.probelight.measure());
  const v0 = await p2.evaluate(() => window.probelight.view());
  results.phone_view = [v0.pixelRatio, v0.devicePixelRatio, v0.canvas[0], v0.canvas[1], v0.css[0], v0.css[1]];
  results.phone_box = [...m.objectBox, m.width, m.height];
  const cdp = await phone.newCDPSession(p2);
  const [cx, cy] = [v0.css[0] / 2, v0.css[1] / 2];
  const touch = (type, pts) => cdp.send("Input.dispatchTouchEvent", { type, touchPoints: pts.map(([x, y], id) => ({ x, y, id })) });
  const settle = () => p2.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  // pinch out: two fingers from 60 px apart to 260 px apart, vertically through the centre
  await touch("touchStart", [[cx, cy - 30], [cx, cy + 30]]);
  for (let k = 1; k <= 10; k++) {
    await touch("touchMove", [[cx, cy - 30 - 10 * k], [cx, cy + 30 + 10 * k]]);
    await settle();
  }
  await touch("touchEnd", []);
  await settle();
  const v1 = await p2.evaluate(() => window.probelight.view());
  // one finger across: the orbit turns, the distance stays
  await touch("touchStart", [[cx - 80, cy]]);
  for (let k = 1; k <= 8; k++) {
    await touch("touchMove", [[cx - 80 + 20 * k, cy]]);
    await settle();
  }
  await touch("touchEnd", []);
  await settle();
  const v2 = await p2.evaluate(() => window.probelight.view());
  results.phone_pinch = [v0.distance, v1.distance];
  results.phone_drag = [v1.distance, v2.distance, v1.azimuth, v2.azimuth];
  log("phone", JSON.stringify(v0), JSON.stringify(v1), JSON.stringify(v2));
  await phone.close();
  for (const [k, v] of Object.entries(results)) console.log(`RESULT ${k} ${v.join(" ")}`);
} catch (e) {
  console.error(`gloss check failed: ${e.stack ?? e}`);
  process.exitCode = 1;
} finally {
  await browser?.close().catch(() => undefined);
  if (server) server.child.kill("SIGTERM");
}
