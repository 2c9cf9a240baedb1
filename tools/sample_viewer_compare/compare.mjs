#!/usr/bin/env node
// Renders glTF sample models with Tessera (build/bin/render, a scene file per model) and with the Khronos glTF
// Sample Viewer's rendering core (@khronosgroup/gltf-viewer in headless Chromium, SwiftShader WebGL 2), with the
// same camera, the same equirectangular environment (data/environments/studio_sky.hdr) and the same tone mapper
// (Khronos PBR Neutral, exposure 1); reports PSNR per model and writes side-by-side images and results.md.
// Not part of CI: the viewer's environment filtering takes minutes in software. See README.md.
//
// A model with "times" in models.json is compared at each of those animation instants (its animation "animation",
// default 0): Tessera renders with `render SCENE --time T` and the scene's `model: {file, animation}`, the viewer
// with state.animationIndices = [animation] and its animation timer fixed at T.
//
//   node tools/sample_viewer_compare/compare.mjs [--models A,B] [--size 320x240] [--out docs/gltf_compare]
//        [--reuse-tessera] [--reuse-khronos] [--no-docs] [--config models.json]
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import http from "node:http";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { PNG } from "pngjs";

const toolDir = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(toolDir, "../..");
const viewerDist = path.join(toolDir, "node_modules/@khronosgroup/gltf-viewer/dist");
const envImage = path.join(root, "data/environments/studio_sky.hdr");
const pipeline = path.relative(root, path.join(toolDir, "compare.pipeline.yaml"));
// Tessera's equirect lookup is u = atan(x, -z) / 2pi + 0.5 after rotating the direction by `rotation` about +Y;
// the viewer's is u = atan(z, x) / 2pi + 0.5 after its environmentRotation (default 90). Both have v = 0 at +Y.
// With the viewer at 90, Tessera's 180 samples the same texel for every world direction.
const tesseraEnvRotation = 180;

// ---- arguments
const args = process.argv.slice(2);
const opt = { size: "320x240", out: "docs/gltf_compare", models: null, reuseTessera: false, reuseKhronos: false, docs: true,
    config: path.join(toolDir, "models.json") };
for (let i = 0; i < args.length; ++i) {
    const a = args[i];
    if (a === "--size") opt.size = args[++i];
    else if (a === "--out") opt.out = args[++i];
    else if (a === "--models") opt.models = args[++i].split(",");
    else if (a === "--reuse-tessera") opt.reuseTessera = true;
    else if (a === "--reuse-khronos") opt.reuseKhronos = true;
    else if (a === "--no-docs") opt.docs = false;
    else if (a === "--config") opt.config = path.resolve(args[++i]);
    else { console.error(`unknown argument '${a}'`); process.exit(2); }
}
const [width, height] = opt.size.split("x").map(Number);
const config = JSON.parse(fs.readFileSync(opt.config, "utf8"));
let models = config.models;
if (opt.models) models = models.filter((m) => opt.models.includes(m.name));
const work = path.join(toolDir, "out");
fs.mkdirSync(work, { recursive: true });
const outDir = path.resolve(root, opt.out);
const log = (...m) => console.log(`[${new Date().toISOString().slice(11, 19)}]`, ...m);

// ---- glTF bounds (accessor min/max of POSITION through the node hierarchy of the default scene)
function readGltfJson(file) {
    const bytes = fs.readFileSync(file);
    if (bytes.readUInt32LE(0) === 0x46546c67) {  // "glTF"
        const len = bytes.readUInt32LE(12);
        return JSON.parse(bytes.subarray(20, 20 + len).toString("utf8"));
    }
    return JSON.parse(bytes.toString("utf8"));
}
const mul = (a, b) => {
    const r = new Array(16).fill(0);
    for (let c = 0; c < 4; ++c) for (let rr = 0; rr < 4; ++rr) for (let k = 0; k < 4; ++k) r[c * 4 + rr] += a[k * 4 + rr] * b[c * 4 + k];
    return r;
};
function nodeMatrix(n) {
    if (n.matrix) return n.matrix.slice();
    const [tx, ty, tz] = n.translation ?? [0, 0, 0];
    const [x, y, z, w] = n.rotation ?? [0, 0, 0, 1];
    const [sx, sy, sz] = n.scale ?? [1, 1, 1];
    return [
        (1 - 2 * (y * y + z * z)) * sx, (2 * (x * y + z * w)) * sx, (2 * (x * z - y * w)) * sx, 0,
        (2 * (x * y - z * w)) * sy, (1 - 2 * (x * x + z * z)) * sy, (2 * (y * z + x * w)) * sy, 0,
        (2 * (x * z + y * w)) * sz, (2 * (y * z - x * w)) * sz, (1 - 2 * (x * x + y * y)) * sz, 0,
        tx, ty, tz, 1];
}
function gltfBounds(file) {
    const g = readGltfJson(file);
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    const visit = (index, parent) => {
        const n = g.nodes[index];
        const m = mul(parent, nodeMatrix(n));
        if (n.mesh !== undefined)
            for (const p of g.meshes[n.mesh].primitives) {
                const acc = g.accessors[p.attributes.POSITION];
                if (!acc || !acc.min || !acc.max) continue;
                for (let c = 0; c < 8; ++c) {
                    const v = [c & 1 ? acc.max[0] : acc.min[0], c & 2 ? acc.max[1] : acc.min[1], c & 4 ? acc.max[2] : acc.min[2]];
                    for (let k = 0; k < 3; ++k) {
                        const w = m[k] * v[0] + m[4 + k] * v[1] + m[8 + k] * v[2] + m[12 + k];
                        lo[k] = Math.min(lo[k], w);
                        hi[k] = Math.max(hi[k], w);
                    }
                }
            }
        for (const c of n.children ?? []) visit(c, m);
    };
    const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    let roots;
    if (g.scenes && g.scenes.length) roots = g.scenes[g.scene ?? 0].nodes ?? [];
    else {
        const children = new Set((g.nodes ?? []).flatMap((n) => n.children ?? []));
        roots = (g.nodes ?? []).map((_, i) => i).filter((i) => !children.has(i));
    }
    for (const r of roots) visit(r, identity);
    return { lo, hi };
}
function cameraFor(model) {
    const file = path.resolve(root, model.file);
    const { lo, hi } = gltfBounds(file);
    // "frame": {center, radius} in models.json replaces the bounds, where they do not show what moves: a skinned
    // mesh ignores its node's transform (the bounds put it there), an animation can leave the rest pose's box.
    const center = model.frame?.center ?? [0, 1, 2].map((k) => (lo[k] + hi[k]) / 2);
    const radius = model.frame?.radius ?? Math.max(1e-3, Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2);
    const fov = config.fovDegrees;
    // Fit the bounding sphere in the smaller of the vertical and horizontal fov.
    const half = Math.min(fov / 2, (Math.atan(Math.tan((fov * Math.PI) / 360) * (width / height)) * 180) / Math.PI) * Math.PI / 180;
    const dist = (radius / Math.sin(half)) * 1.02;
    const l = Math.hypot(...model.view);
    const dir = model.view.map((v) => v / l);
    const position = center.map((c, k) => c + dir[k] * dist);
    return { position, target: center, fovDegrees: fov, yfovRadians: (fov * Math.PI) / 180, near: Math.max(1e-3, (dist - radius) * 0.5), far: (dist + radius) * 2, radius };
}

// ---- Tessera
const fmt = (v) => `[${v.map((x) => Number(x.toPrecision(7))).join(", ")}]`;
// instant: null (the scene's default: the first animation, at scene time 0) or {animation, time}.
function renderTessera(model, cam, outPng, withModel = true, instant = null, label = model.name) {
    const scene = path.join(work, `${withModel ? label : model.name + ".background"}.scene.yaml`);
    const modelLines = instant
        ? ["    model:", `      file: ${model.file}`, `      animation: ${instant.animation}`]
        : [`    model: ${model.file}`];
    fs.writeFileSync(scene, [
        "schema: scene/1",
        `pipeline: ${pipeline}`,
        `camera: {position: ${fmt(cam.position)}, target: ${fmt(cam.target)}, fov: ${cam.fovDegrees}, near: ${Number(cam.near.toPrecision(6))}, far: ${Number(cam.far.toPrecision(6))}}`,
        "ambient: [0, 0, 0]",
        `environment: {image: data/environments/studio_sky.hdr, intensity: 1.0, size: 256, rotation: ${tesseraEnvRotation}}`,
        "lights: []",
        ...(withModel ? ["objects:", "  - name: asset", ...modelLines] : ["objects: []"]),
        ""].join("\n"));
    const t0 = Date.now();
    const timeArgs = withModel && instant ? ["--time", String(instant.time)] : [];
    // render refuses model files outside the project unless their folder is allowed (e.g. Debian's assimp-testmodels).
    const modelDir = path.dirname(path.resolve(root, model.file));
    const allowArgs = withModel && path.relative(root, modelDir).startsWith("..") ? ["--allow-root", modelDir] : [];
    const r = spawnSync("nice", ["-n", "10", path.join(root, "build/bin/render"), scene, "--out", outPng, "--size", `${width}x${height}`, "--quality", "high", ...timeArgs, ...allowArgs], {
        cwd: root, encoding: "utf8", env: { ...process.env, TESSERA_BACKEND: process.env.TESSERA_BACKEND ?? "egl", LP_NUM_THREADS: process.env.LP_NUM_THREADS ?? "2" },
    });
    const ms = Date.now() - t0;
    const output = (r.stdout + r.stderr).trim();
    if (r.status !== 0 || !fs.existsSync(outPng)) throw new Error(`Tessera render failed (${r.status}): ${output}`);
    return { ms, output };
}

// ---- Khronos viewer in headless Chromium
const mime = { ".html": "text/html", ".js": "text/javascript", ".mjs": "text/javascript", ".wasm": "application/wasm", ".png": "image/png",
    ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".gltf": "model/gltf+json", ".glb": "model/gltf-binary", ".bin": "application/octet-stream", ".hdr": "application/octet-stream" };
// The viewer's assets/images/lut_sheen_E.png is not in the npm package: the same table is built here, the
// albedo of KHR_materials_sheen's Charlie lobe (Estevez and Kulla 2017: the distribution and their fitted visibility,
// as shaders/include/tessera/sheen.glsl and tests/gl/pbr_reference.hpp write them) for N.V along x and sheen roughness
// along y (row 0 roughness near 0, as the viewer samples it), by midpoint quadrature over the hemisphere.
function sheenAlbedo(NoV, roughness) {
    const a = Math.max(roughness * roughness, 1e-6);
    const curve = (x) => {
        const t = (1 - a) * (1 - a), m = (p, q) => p + (q - p) * t;
        return m(21.5473, 25.3245) / (1 + m(3.82987, 3.32435) * Math.pow(x, m(0.19823, 0.16801))) + m(-1.9776, -1.27393) * x + m(-4.32054, -4.85967);
    };
    const lambda = (c) => (c < 0.5 ? Math.exp(curve(c)) : Math.exp(2 * curve(0.5) - curve(1 - c)));
    const V = [Math.sqrt(1 - NoV * NoV), 0, NoV];
    const steps = 128, dTheta = Math.PI / 2 / steps, dPhi = Math.PI / steps;
    let sum = 0;
    for (let i = 0; i < steps; ++i) {
        const theta = (i + 0.5) * dTheta, st = Math.sin(theta), ct = Math.cos(theta);
        for (let j = 0; j < steps; ++j) {
            const phi = (j + 0.5) * dPhi;
            const H = [V[0] + st * Math.cos(phi), st * Math.sin(phi), V[2] + ct];
            const hz = H[2] / Math.hypot(H[0], H[1], H[2]);
            const D = (2 + 1 / a) * Math.pow(Math.max(1 - hz * hz, 0), 0.5 / a) / (2 * Math.PI);
            const vis = Math.min(Math.max(1 / ((1 + lambda(NoV) + lambda(ct)) * 4 * NoV * ct), 0), 1);
            sum += D * vis * ct * st * dTheta * dPhi * 2;
        }
    }
    return sum;
}
function sheenLutPng() {
    const size = 32;
    const png = new PNG({ width: size, height: size });
    for (let y = 0; y < size; ++y)
        for (let x = 0; x < size; ++x) {
            const e = Math.round(255 * Math.min(1, sheenAlbedo((x + 0.5) / size, Math.max((y + 0.5) / size, 0.07))));
            const i = (y * size + x) * 4;
            png.data[i] = png.data[i + 1] = png.data[i + 2] = e;
            png.data[i + 3] = 255;
        }
    return PNG.sync.write(png);
}
function startServer() {
    const lut = sheenLutPng();
    const server = http.createServer((req, res) => {
        const url = decodeURIComponent(new URL(req.url, "http://x").pathname);
        let file = null;
        if (url === "/viewer.html") file = path.join(toolDir, "viewer.html");
        else if (url === "/env.hdr") file = envImage;
        else if (url === "/favicon.ico") { res.writeHead(204); res.end(); return; }
        else if (url === "/lut_sheen_E.png") { res.writeHead(200, { "Content-Type": "image/png" }); res.end(lut); return; }
        else if (url.startsWith("/viewer/")) file = path.join(viewerDist, path.normalize(url.slice(8)));
        else {
            const m = url.match(/^\/models\/(\d+)\/(.+)$/);
            if (m && config.models[+m[1]]) file = path.join(path.dirname(path.resolve(root, config.models[+m[1]].file)), path.normalize(m[2]));  // by the index in the whole list (--models filters it)
        }
        if (!file || !fs.existsSync(file) || !fs.statSync(file).isFile()) { res.writeHead(404); res.end(); return; }
        res.writeHead(200, { "Content-Type": mime[path.extname(file).toLowerCase()] ?? "application/octet-stream" });
        fs.createReadStream(file).pipe(res);
    });
    return new Promise((resolve) => server.listen(0, "127.0.0.1", () => resolve(server)));
}
async function renderKhronos(jobs) {
    const { default: puppeteer } = await import("puppeteer-core");
    const server = await startServer();
    const base = `http://127.0.0.1:${server.address().port}`;
    const browser = await puppeteer.launch({
        executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
        headless: true,  // the new headless mode
        protocolTimeout: 60 * 60 * 1000,
        args: ["--headless=new", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox", "--disable-gpu-watchdog",
            "--ignore-gpu-blocklist", "--disable-dev-shm-usage", `--window-size=${width},${height}`],
    });
    // Chromium raises its browser and GPU processes to nice -8 (display priority); keep every thread of the
    // browser and its children at nice 10 so a software-rendered frame does not starve the rest of the machine.
    const browserPid = browser.process()?.pid;
    const renice = () => {
        if (!browserPid) return;
        const pids = [browserPid];
        for (let i = 0; i < pids.length; ++i) {
            try {
                for (const t of fs.readdirSync(`/proc/${pids[i]}/task`)) {
                    const kids = fs.readFileSync(`/proc/${pids[i]}/task/${t}/children`, "utf8").trim();
                    if (kids) pids.push(...kids.split(/\s+/).map(Number));
                }
            } catch { /* exited */ }
        }
        const tids = pids.flatMap((p) => { try { return fs.readdirSync(`/proc/${p}/task`); } catch { return []; } });
        if (tids.length) spawnSync("renice", ["-n", "10", "-p", ...tids], { stdio: "ignore" });
    };
    renice();
    const reniceTimer = setInterval(renice, 5000);
    const results = {};
    try {
        const page = await browser.newPage();
        page.on("console", (m) => { if (m.type() === "error" || m.type() === "warn" || m.type() === "warning") log(`viewer ${m.type()}: ${m.text()}`); });
        page.on("pageerror", (e) => log(`viewer page error: ${e.message}`));
        await page.setViewport({ width, height, deviceScaleFactor: 1 });
        await page.goto(`${base}/viewer.html`);
        await page.waitForFunction("window.viewerReady === true", { timeout: 60000 });
        log("viewer WebGL:", JSON.stringify(await page.evaluate(() => window.viewerInfo())));
        log("viewer: filtering the environment (GGX, Lambertian, sheen cubes and LUTs; minutes in SwiftShader) ...");
        const env = await page.evaluate((a, b) => window.setupEnvironment(a, b), `${base}/env.hdr`, `${base}/lut_sheen_E.png`);
        log(`viewer: environment ready in ${(env.ms / 1000).toFixed(1)} s (mip count ${env.mipCount}, intensity scale ${env.intensityScale})`);
        results.environmentMs = env.ms;
        let loaded = null, load = null;
        for (const { model, index, cam, outPng, instant, label } of jobs) {
            if (loaded !== index) {  // jobs of one model are consecutive: load it once for all its instants
                const url = `${base}/models/${index}/${encodeURIComponent(path.basename(model.file))}`;
                load = await page.evaluate((u) => window.loadModel(u), url);
                loaded = index;
                log(`viewer: ${model.name} loaded in ${(load.loadMs / 1000).toFixed(1)} s (${load.animations} animations)`);
                if (instant && instant.animation >= load.animations) log(`viewer: ${model.name} has no animation ${instant.animation}`);
            }
            const r = await page.evaluate((c, w, h, a, t) => window.renderModel(c, w, h, a, t), cam, width, height,
                instant ? instant.animation : null, instant ? instant.time : null);
            fs.writeFileSync(outPng, Buffer.from(r.png.split(",")[1], "base64"));
            results[label] = { loadMs: load.loadMs, firstFrameMs: r.firstFrameMs, frameMs: r.frameMs, glError: r.glError, timerSec: r.elapsedSec };
            log(`viewer: ${label}${instant ? ` (animation ${instant.animation}, timer at ${r.elapsedSec} s)` : ""} first frame ${(r.firstFrameMs / 1000).toFixed(1)} s, frame ${r.frameMs.toFixed(0)} ms, glError ${r.glError}`);
        }
    } finally {
        clearInterval(reniceTimer);
        await browser.close();
        server.close();
    }
    return results;
}

// ---- images
const readPng = (f) => PNG.sync.read(fs.readFileSync(f));
const srgbEncode = (c) => (c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055);
// The viewer encodes with pow(c, 1/2.2), Tessera with the exact sRGB curve: this re-encodes a viewer pixel
// with the exact curve, to separate that difference from shading differences.
const reencode = new Uint8Array(256).map((_, v) => Math.round(255 * srgbEncode(Math.pow(v / 255, 2.2))));
function psnr(a, b, map = null, mask = null) {
    let se = 0, n = 0;
    for (let i = 0; i < a.width * a.height; ++i) {
        if (mask && !mask[i]) continue;
        ++n;
        for (let k = 0; k < 3; ++k) {
            const bv = map ? map[b.data[i * 4 + k]] : b.data[i * 4 + k];
            const d = a.data[i * 4 + k] - bv;
            se += d * d;
        }
    }
    if (n === 0) return NaN;
    const mse = se / (n * 3);
    return mse === 0 ? Infinity : 10 * Math.log10((255 * 255) / mse);
}
function sideBySide(a, b, file) {
    const gap = 4;
    const out = new PNG({ width: a.width * 2 + gap, height: a.height });
    out.data.fill(255);
    for (let y = 0; y < a.height; ++y)
        for (let x = 0; x < a.width; ++x)
            for (let k = 0; k < 4; ++k) {
                out.data[(y * out.width + x) * 4 + k] = k === 3 ? 255 : a.data[(y * a.width + x) * 4 + k];
                out.data[(y * out.width + x + a.width + gap) * 4 + k] = k === 3 ? 255 : b.data[(y * b.width + x) * 4 + k];
            }
    fs.writeFileSync(file, PNG.sync.write(out));
}
function diffImage(a, b, file) {
    const out = new PNG({ width: a.width, height: a.height });
    for (let i = 0; i < a.width * a.height; ++i) {
        for (let k = 0; k < 3; ++k) out.data[i * 4 + k] = Math.min(255, 4 * Math.abs(a.data[i * 4 + k] - b.data[i * 4 + k]));
        out.data[i * 4 + 3] = 255;
    }
    fs.writeFileSync(file, PNG.sync.write(out));
}

// ---- main
const t0 = Date.now();
// One job per model, or one per animation instant of a model with "times" (label NAME_tT.TT).
const timeKey = (t) => t.toFixed(2);
const jobs = models.flatMap((model) => {
    const base = { model, index: config.models.indexOf(model), cam: cameraFor(model) };
    if (!Array.isArray(model.times) || model.times.length === 0) return [{ ...base, instant: null, label: model.name }];
    return model.times.map((time) => ({ ...base, instant: { animation: model.animation ?? 0, time }, label: `${model.name}_t${timeKey(time)}` }));
});
const tessera = {};
const backgroundsDone = new Set();
for (const job of jobs) {
    job.tesseraPng = path.join(work, `${job.label}.tessera.png`);
    job.outPng = path.join(work, `${job.label}.khronos.png`);
    job.backgroundPng = path.join(work, `${job.model.name}.tessera_background.png`);  // the same for every instant
    const reuse = opt.reuseTessera && fs.existsSync(job.tesseraPng) && fs.existsSync(job.backgroundPng);
    if (reuse) continue;
    log(`tessera: ${job.label}${job.instant ? ` (animation ${job.instant.animation}, --time ${job.instant.time})` : ""} ...`);
    try {
        tessera[job.label] = renderTessera(job.model, job.cam, job.tesseraPng, true, job.instant, job.label);
        // The environment alone, for the mask of the model's pixels in Tessera's image.
        if (!backgroundsDone.has(job.model.name)) renderTessera(job.model, job.cam, job.backgroundPng, false);
        backgroundsDone.add(job.model.name);
        log(`tessera: ${job.label} in ${(tessera[job.label].ms / 1000).toFixed(1)} s`);
    } catch (e) {
        log(`tessera: ${job.label} FAILED: ${e.message}`);
        tessera[job.label] = { error: e.message };
    }
}
let khronos = {};
const khronosJobs = jobs.filter((j) => !(opt.reuseKhronos && fs.existsSync(j.outPng)));
if (khronosJobs.length) khronos = await renderKhronos(khronosJobs);

const rows = [];
if (opt.docs) fs.mkdirSync(outDir, { recursive: true });
for (const job of jobs) {
    const name = job.label;
    if (!fs.existsSync(job.tesseraPng) || !fs.existsSync(job.outPng)) { rows.push({ name, error: tessera[name]?.error ?? "missing render" }); continue; }
    const a = readPng(job.tesseraPng), b = readPng(job.outPng);
    if (a.width !== b.width || a.height !== b.height) { rows.push({ name, error: `sizes differ: ${a.width}x${a.height} vs ${b.width}x${b.height}` }); continue; }
    // Pixels where Tessera's image differs from its environment-only image: the model as Tessera draws it.
    let mask = null, coverage = NaN;
    if (fs.existsSync(job.backgroundPng)) {
        const bg = readPng(job.backgroundPng);
        mask = new Uint8Array(a.width * a.height);
        for (let i = 0; i < mask.length; ++i)
            for (let k = 0; k < 3; ++k) if (a.data[i * 4 + k] !== bg.data[i * 4 + k]) mask[i] = 1;
        coverage = mask.reduce((s, v) => s + v, 0) / mask.length;
    }
    const row = { name, model: job.model.name, time: job.instant?.time, animation: job.instant?.animation, file: job.model.file, psnr: psnr(a, b), psnrSrgb: psnr(a, b, reencode),
        psnrModel: mask ? psnr(a, b, null, mask) : NaN, psnrModelSrgb: mask ? psnr(a, b, reencode, mask) : NaN, coverage, camera: job.cam, tessera: tessera[name], khronos: khronos[name] };
    rows.push(row);
    log(`${name}: PSNR ${row.psnr.toFixed(2)} dB (viewer re-encoded with the exact sRGB curve: ${row.psnrSrgb.toFixed(2)} dB; over Tessera's model pixels, ${(100 * coverage).toFixed(0)}% of the image: ${row.psnrModel.toFixed(2)} dB, re-encoded: ${row.psnrModelSrgb.toFixed(2)} dB)`);
    if (opt.docs) {
        sideBySide(a, b, path.join(outDir, `${name}.png`));
        diffImage(a, b, path.join(outDir, `${name}_diff.png`));
    }
}
// For each animated model, how much the pose changes between its instants: PSNR between the first instant's image
// and each later one, per renderer (a high value would mean the instants look alike, i.e. the time was not applied).
const between = [];
for (const model of models.filter((m) => Array.isArray(m.times) && m.times.length > 1)) {
    const own = jobs.filter((j) => j.model === model && fs.existsSync(j.tesseraPng) && fs.existsSync(j.outPng));
    for (const j of own.slice(1)) {
        const e = { model: model.name, from: own[0].instant.time, to: j.instant.time,
            tessera: psnr(readPng(own[0].tesseraPng), readPng(j.tesseraPng)), khronos: psnr(readPng(own[0].outPng), readPng(j.outPng)) };
        between.push(e);
        log(`${model.name}: t ${e.from} against t ${e.to}: Tessera ${e.tessera.toFixed(2)} dB, viewer ${e.khronos.toFixed(2)} dB (PSNR between the instants' images)`);
    }
}
const totalS = (Date.now() - t0) / 1000;
log(`done in ${totalS.toFixed(0)} s`);
fs.writeFileSync(path.join(work, "results.json"), JSON.stringify({ width, height, totalS, environmentMs: khronos.environmentMs, rows, between }, null, 2));

if (opt.docs) {
    // The model's notes on its first row; an instant's own note (timeNotes, keyed by the time as in the label) on its row.
    const byName = Object.fromEntries(config.models.map((m) => [m.name, m]));
    const noted = new Set();
    const noteFor = (r) => {
        const m = byName[r.model] ?? {};
        const parts = [];
        if (!noted.has(r.model)) { noted.add(r.model); if (m.notes) parts.push(m.notes); }
        else if (r.time !== undefined) parts.push("(see the first row of this model)");
        if (r.time !== undefined && m.timeNotes?.[timeKey(r.time)]) parts.push(m.timeNotes[timeKey(r.time)]);
        return parts.join(" ");
    };
    const f2 = (x) => (Number.isFinite(x) ? x.toFixed(2) : "inf");
    const lines = [
        "# Tessera vs the Khronos glTF Sample Viewer",
        "",
        "Generated by `tools/sample_viewer_compare/run.sh` (see its README.md); the notes column comes from",
        "`tools/sample_viewer_compare/models.json`, written by hand after looking at the images.",
        "",
        `Each image is ${width}x${height}: Tessera (\`build/bin/render\`, scene file with \`tools/sample_viewer_compare/compare.pipeline.yaml\`)`,
        "on the left, `@khronosgroup/gltf-viewer` 1.1.0 in headless Chromium (SwiftShader WebGL 2) on the right. Both use the same",
        "camera (45 degree vertical fov framing the bounding sphere), `data/environments/studio_sky.hdr` as image-based light and",
        "background (unblurred), Khronos PBR Neutral at exposure 1, no MSAA, no bloom, no depth of field, no shadows. The files'",
        "own KHR_lights_punctual lights are on in both; the files' cameras are not used. `NAME_diff.png` is |Tessera - Khronos| x 4.",
        "",
        "Animated models are compared at the instants listed in `models.json` (rows `NAME_tT`, T in seconds): Tessera renders",
        "`build/bin/render SCENE --time T` with the scene's `model: {file, animation: N}`, the viewer plays only animation N",
        "(`state.animationIndices = [N]`) with its animation timer fixed at T (`animationTimer.setFixedTime(T)`). Both wrap T by",
        "the animation's last key time. The camera frames the rest pose's bounds (the same camera for every instant). Models",
        "without times: Tessera plays the first animation at t = 0, the viewer shows the rest pose (no animation).",
        "",
        "PSNR is over all pixels, R, G and B, 8-bit. The viewer encodes its output with pow(c, 1/2.2) where Tessera uses the",
        "exact sRGB curve; the second PSNR column re-encodes each viewer pixel with the exact curve (through its 8-bit value)",
        "to separate that difference from shading differences.",
        "",
        "The third PSNR column is over the model's pixels only (where Tessera's image differs from its environment-only",
        "render of the same camera; their share of the image is given), to separate the backgrounds' difference (see below);",
        "the fourth is the same with the viewer's pixels re-encoded as in the second.",
        "",
        "| model | PSNR (dB) | PSNR, viewer re-encoded to sRGB (dB) | PSNR, model pixels (dB) | PSNR, model pixels, re-encoded (dB) | model pixels | images | notes |",
        "| --- | ---: | ---: | ---: | ---: | ---: | --- | --- |",
        ...rows.map((r) => r.error
            ? `| ${r.name} | - | - | - | - | - | - | not compared: ${r.error.split("\n")[0].slice(0, 200)} |`
            : `| ${r.name} | ${f2(r.psnr)} | ${f2(r.psnrSrgb)} | ${f2(r.psnrModel)} | ${f2(r.psnrModelSrgb)} | ${Number.isFinite(r.coverage) ? (100 * r.coverage).toFixed(0) + "%" : "-"} | [side by side](${r.name}.png), [diff](${r.name}_diff.png) | ${noteFor(r)} |`),
        "",
    ];
    if (between.length)
        lines.push("How far each animated model moves between its instants: PSNR between the first instant's image and the later one,",
            "per renderer (the same camera; low values mean the poses differ, so the time is applied):", "",
            "| model | instants (s) | Tessera t1 vs t2 (dB) | viewer t1 vs t2 (dB) |", "| --- | --- | ---: | ---: |",
            ...between.map((e) => `| ${e.model} | ${e.from}, ${e.to} | ${f2(e.tessera)} | ${f2(e.khronos)} |`), "");
    if (khronos.environmentMs !== undefined)
        lines.push(`Run time of this run: ${totalS.toFixed(0)} s in all, of which the viewer's environment filtering took ${(khronos.environmentMs / 1000).toFixed(0)} s.`, "");
    const extra = path.join(toolDir, "results_notes.md");
    if (fs.existsSync(extra)) lines.push(fs.readFileSync(extra, "utf8"));
    fs.writeFileSync(path.join(outDir, "results.md"), lines.join("\n"));
    log(`wrote ${path.relative(root, outDir)}/results.md`);
}
