// A real client for the glTF export: serves a page on 127.0.0.1 that loads
// a .glb with three.js's GLTFLoader, plays its animation with an
// AnimationMixer, and, in Debian's headless Chromium driven by
// playwright-core, poses it at the clip times asked for. For each time it
// writes a screenshot and the world position three.js gives every joint
// node. tests/export_browser.rs checks both against the baked CSV.
//
// node tests/js/browser.mjs MODEL.glb OUT_DIR WIDTH HEIGHT X0 GROUND T1 [T2 ...]
//
// The camera is orthographic and frames exactly the sketch's canvas
// (1 px = 1 cm, x from the doodle's first sample, y up from the ground), so
// a screenshot pixel is a canvas pixel.
import { createServer } from "node:http";
import { readFile, writeFile, mkdir } from "node:fs/promises";
import { join, dirname } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const [model, outDir, width, height, x0, ground, ...times] = process.argv.slice(2);
const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const three = join(root, "node_modules", "three");

const page = `<!doctype html>
<html><head><meta charset="utf-8">
<style>html,body{margin:0;background:#fff}canvas{display:block}</style>
<script type="importmap">
{ "imports": { "three": "/three/build/three.module.js", "three/addons/": "/three/examples/jsm/" } }
</script></head><body>
<script type="module">
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
const [W, H, X0, G] = [${width}, ${height}, ${x0}, ${ground}];
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(W, H);
renderer.setClearColor(0xffffff, 1);
document.body.appendChild(renderer.domElement);
const scene = new THREE.Scene();
// Canvas x in [0, W] is x_m in [-X0, W - X0] / 100; canvas y in [0, H]
// (down) is y_m in [G / 100, (G - H) / 100].
const camera = new THREE.OrthographicCamera(-X0 / 100, (W - X0) / 100, G / 100, (G - H) / 100, 0.1, 100);
camera.position.set(0, 0, 10);
camera.lookAt(0, 0, 0);
const gltf = await new GLTFLoader().loadAsync("/model.glb");
scene.add(gltf.scene);
const mixer = new THREE.AnimationMixer(gltf.scene);
mixer.clipAction(gltf.animations[0]).play();
window.duration = gltf.animations[0].duration;
window.pose = (t) => {
  mixer.setTime(t);
  gltf.scene.updateMatrixWorld(true);
  renderer.render(scene, camera);
  const joints = {};
  gltf.scene.traverse((o) => {
    if (o.isBone || (o.name && !o.isMesh && o.name !== "character")) {
      const p = new THREE.Vector3();
      o.getWorldPosition(p);
      joints[o.name] = [p.x, p.y, p.z];
    }
  });
  return joints;
};
window.ready = true;
</script></body></html>`;

const types = { ".js": "text/javascript", ".html": "text/html", ".glb": "model/gltf-binary" };
const server = createServer(async (req, res) => {
  try {
    const url = new URL(req.url, "http://127.0.0.1");
    let body, type;
    if (url.pathname === "/favicon.ico") {
      res.writeHead(204).end();
      return;
    } else if (url.pathname === "/") {
      [body, type] = [page, types[".html"]];
    } else if (url.pathname === "/model.glb") {
      [body, type] = [await readFile(model), types[".glb"]];
    } else if (url.pathname.startsWith("/three/") && !url.pathname.includes("..")) {
      [body, type] = [await readFile(join(three, url.pathname.slice(7))), types[".js"]];
    } else {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { "content-type": type }).end(body);
  } catch (e) {
    res.writeHead(404).end(String(e));
  }
});
await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
const port = server.address().port;

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: [
    "--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
    "--use-angle=swiftshader", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
  ],
});
try {
  const tab = await browser.newPage({ viewport: { width: Number(width), height: Number(height) } });
  const errors = [];
  tab.on("pageerror", (e) => errors.push(String(e)));
  tab.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  await tab.goto(`http://127.0.0.1:${port}/`);
  await tab.waitForFunction(() => window.ready === true || false, null, { timeout: 30000 }).catch((e) => {
    throw new Error(`the page did not load the model: ${errors.join("; ") || e}`);
  });
  await mkdir(outDir, { recursive: true });
  const result = { duration: await tab.evaluate(() => window.duration), renderer: "", frames: [] };
  result.renderer = await tab.evaluate(() => {
    const gl = document.querySelector("canvas").getContext("webgl2");
    const info = gl && gl.getExtension("WEBGL_debug_renderer_info");
    return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : "unknown";
  });
  for (const [i, t] of times.entries()) {
    const joints = await tab.evaluate((t) => window.pose(t), Number(t));
    const shot = join(outDir, `three-${i}.png`);
    await tab.locator("canvas").screenshot({ path: shot });
    result.frames.push({ t: Number(t), joints, screenshot: shot });
  }
  result.errors = errors;
  await writeFile(join(outDir, "three.json"), JSON.stringify(result, null, 1));
  console.log(JSON.stringify({ ok: true, renderer: result.renderer, frames: result.frames.length, errors }));
} finally {
  await browser.close();
  server.close();
}
