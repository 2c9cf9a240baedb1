#!/usr/bin/env node
// Renders glTF sample models with Tessera (build/bin/render, a scene file per model) and with the Khronos glTF
// Sample Viewer's rendering core (@khronosgroup/gltf-viewer in headless Chromium, SwiftShader WebGL 2), with the
// same camera, the same equirectangular environment (data/environments/studio_sky.hdr) and the same tone mapper
// (Khronos PBR Neutral, exposure 1); reports PSNR per model and writes side-by-side images and results.md.
// Not part of CI: the viewer's environment filtering takes minutes in software. See README.md.
//
//   node tools/sample_viewer_compare/compare.mjs [--models A,B] [--size 320x240] [--out docs/gltf_compare]
//        [--reuse-tessera] [--reuse-khronos] [--no-docs]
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
const opt = { size: "320x240", out: "docs/gltf_compare", models: null, reuseTessera: false, reuseKhronos: false, docs: true };
for (let i = 0; i < args.length; ++i) {
    const a = args[i];
    if (a === "--size") opt.size = args[++i];
    else if (a === "--out") opt.out = args[++i];
    else if (a === "--models") opt.models = args[++i].split(",");
    else if (a === "--reuse-tessera") opt.reuseTessera = true;
    else if (a === "--reuse-khronos") opt.reuseKhronos = true;
    else if (a === "--no-docs") opt.docs = false;
    else { console.error(`unknown argument '${a}'`); process.exit(2); }
}
const [width, height] = opt.size.split("x").map(Number);
const config = JSON.parse(fs.readFileSync(path.join(toolDir, "models.json"), "utf8"));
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
    const center = [0, 1, 2].map((k) => (lo[k] + hi[k]) / 2);
    const radius = Math.max(1e-3, Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2);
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
function renderTessera(model, cam, outPng, withModel = true) {
    const scene = path.join(work, `${model.name}${withModel ? "" : ".background"}.scene.yaml`);
    fs.writeFileSync(scene, [
        "schema: scene/1",
        `pipeline: ${pipeline}`,
        `camera: {position: ${fmt(cam.position)}, target: ${fmt(cam.target)}, fov: ${cam.fovDegrees}, near: ${Number(cam.near.toPrecision(6))}, far: ${Number(cam.far.toPrecision(6))}}`,
        "ambient: [0, 0, 0]",
        `environment: {image: data/environments/studio_sky.hdr, intensity: 1.0, size: 256, rotation: ${tesseraEnvRotation}}`,
        "lights: []",
        ...(withModel ? ["objects:", "  - name: asset", `    model: ${model.file}`] : ["objects: []"]),
        ""].join("\n"));
    const t0 = Date.now();
    const r = spawnSync("nice", ["-n", "10", path.join(root, "build/bin/render"), scene, "--out", outPng, "--size", `${width}x${height}`], {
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
function sheenLutPng() {
    // Placeholder for the viewer's assets/images/lut_sheen_E.png (not in the npm package): only read for
    // KHR_materials_sheen, which none of the compared models uses.
    const png = new PNG({ width: 4, height: 4 });
    png.data.fill(0);
    for (let i = 3; i < png.data.length; i += 4) png.data[i] = 255;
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
            if (m && models[+m[1]]) file = path.join(path.dirname(path.resolve(root, models[+m[1]].file)), path.normalize(m[2]));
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
        for (const { model, index, cam, outPng } of jobs) {
            const url = `${base}/models/${index}/${encodeURIComponent(path.basename(model.file))}`;
            const r = await page.evaluate((u, c, w, h) => window.renderModel(u, c, w, h), url, cam, width, height);
            fs.writeFileSync(outPng, Buffer.from(r.png.split(",")[1], "base64"));
            results[model.name] = { loadMs: r.loadMs, firstFrameMs: r.firstFrameMs, frameMs: r.frameMs, glError: r.glError };
            log(`viewer: ${model.name} load ${(r.loadMs / 1000).toFixed(1)} s, first frame ${(r.firstFrameMs / 1000).toFixed(1)} s, frame ${r.frameMs.toFixed(0)} ms, glError ${r.glError}`);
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
const jobs = models.map((model) => ({ model, index: config.models.indexOf(model), cam: cameraFor(model) }));
const tessera = {};
for (const job of jobs) {
    job.tesseraPng = path.join(work, `${job.model.name}.tessera.png`);
    job.outPng = path.join(work, `${job.model.name}.khronos.png`);
    job.backgroundPng = path.join(work, `${job.model.name}.tessera_background.png`);
    const reuse = opt.reuseTessera && fs.existsSync(job.tesseraPng) && fs.existsSync(job.backgroundPng);
    if (reuse) continue;
    log(`tessera: ${job.model.name} ...`);
    try {
        tessera[job.model.name] = renderTessera(job.model, job.cam, job.tesseraPng);
        // The environment alone, for the mask of the model's pixels in Tessera's image.
        renderTessera(job.model, job.cam, job.backgroundPng, false);
        log(`tessera: ${job.model.name} in ${(tessera[job.model.name].ms / 1000).toFixed(1)} s`);
    } catch (e) {
        log(`tessera: ${job.model.name} FAILED: ${e.message}`);
        tessera[job.model.name] = { error: e.message };
    }
}
let khronos = {};
const khronosJobs = jobs.filter((j) => !(opt.reuseKhronos && fs.existsSync(j.outPng)));
if (khronosJobs.length) khronos = await renderKhronos(khronosJobs);

const rows = [];
if (opt.docs) fs.mkdirSync(outDir, { recursive: true });
for (const job of jobs) {
    const name = job.model.name;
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
    const row = { name, file: job.model.file, psnr: psnr(a, b), psnrSrgb: psnr(a, b, reencode),
        psnrModel: mask ? psnr(a, b, null, mask) : NaN, coverage, camera: job.cam, tessera: tessera[name], khronos: khronos[name] };
    rows.push(row);
    log(`${name}: PSNR ${row.psnr.toFixed(2)} dB (viewer re-encoded with the exact sRGB curve: ${row.psnrSrgb.toFixed(2)} dB; over Tessera's model pixels, ${(100 * coverage).toFixed(0)}% of the image: ${row.psnrModel.toFixed(2)} dB)`);
    if (opt.docs) {
        sideBySide(a, b, path.join(outDir, `${name}.png`));
        diffImage(a, b, path.join(outDir, `${name}_diff.png`));
    }
}
const totalS = (Date.now() - t0) / 1000;
log(`done in ${totalS.toFixed(0)} s`);
fs.writeFileSync(path.join(work, "results.json"), JSON.stringify({ width, height, totalS, environmentMs: khronos.environmentMs, rows }, null, 2));

if (opt.docs) {
    const notes = Object.fromEntries(config.models.map((m) => [m.name, m.notes ?? ""]));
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
        "own KHR_lights_punctual lights are on in both; the files' cameras and animations are not used. `NAME_diff.png` is |Tessera - Khronos| x 4.",
        "",
        "PSNR is over all pixels, R, G and B, 8-bit. The viewer encodes its output with pow(c, 1/2.2) where Tessera uses the",
        "exact sRGB curve; the second PSNR column re-encodes each viewer pixel with the exact curve (through its 8-bit value)",
        "to separate that difference from shading differences.",
        "",
        "The third PSNR column is over the model's pixels only (where Tessera's image differs from its environment-only",
        "render of the same camera; their share of the image is given), to separate the backgrounds' difference (see below).",
        "",
        "| model | PSNR (dB) | PSNR, viewer re-encoded to sRGB (dB) | PSNR, model pixels (dB) | model pixels | images | notes |",
        "| --- | ---: | ---: | ---: | ---: | --- | --- |",
        ...rows.map((r) => r.error
            ? `| ${r.name} | - | - | - | - | - | not compared: ${r.error.split("\n")[0].slice(0, 200)} |`
            : `| ${r.name} | ${f2(r.psnr)} | ${f2(r.psnrSrgb)} | ${f2(r.psnrModel)} | ${Number.isFinite(r.coverage) ? (100 * r.coverage).toFixed(0) + "%" : "-"} | [side by side](${r.name}.png), [diff](${r.name}_diff.png) | ${notes[r.name]} |`),
        "",
    ];
    if (khronos.environmentMs !== undefined)
        lines.push(`Run time of this run: ${totalS.toFixed(0)} s in all, of which the viewer's environment filtering took ${(khronos.environmentMs / 1000).toFixed(0)} s.`, "");
    const extra = path.join(toolDir, "results_notes.md");
    if (fs.existsSync(extra)) lines.push(fs.readFileSync(extra, "utf8"));
    fs.writeFileSync(path.join(outDir, "results.md"), lines.join("\n"));
    log(`wrote ${path.relative(root, outDir)}/results.md`);
}
