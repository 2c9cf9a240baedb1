#!/usr/bin/python3
"""Writes docs/benchmarks.md and docs/images/bench_*.png from the JSON files of scripts/bench_suite.sh.

    scripts/bench_report.py docs/bench/llvmpipe [docs/bench/nvidia ...]

Each directory is one device's run (its JSON files name the device). Hand-written notes live in
docs/benchmarks_notes.md and are appended unchanged."""
import datetime
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ORDER = ["temple_passes", "cube_methods", "shadow_cache", "bloom_dof_variants", "post_forms", "post_forms_reference",
         "terrain_smoothing", "tessellation_modes", "light_count", "resolution", "shadow_cascades", "shadow_pcf",
         "temple_before_environment", "environment_sky", "environment_hdr", "pbr_vs_seed", "gltf_load",
         "objects_cached", "objects_uncached", "objects_instancing", "objects_submission",
         "lights_clustered", "lights_clustered_scaled", "lights_reference", "temple_lighting",
         "temple_prepass", "night_lighting"]
TITLES = {
    "temple_passes": "Temple scene, per pass",
    "cube_methods": "Cube shadows: six passes vs layered geometry stage vs instanced gl_Layer (caching off)",
    "shadow_cache": "Static shadow caching (cube shadow scene)",
    "bloom_dof_variants": "Bloom and DOF: seed reference (Gaussian + 9 layers) vs fast (mip chain + gather)",
    "post_forms": "Post stages: fragment vs compute form (fast variants)",
    "post_forms_reference": "Post stages: fragment vs compute form (reference variants)",
    "terrain_smoothing": "Terrain smoothing: per sample (seed) vs precomputed texture",
    "tessellation_modes": "Tessellation: distance (seed) vs screen-space edge length",
    "light_count": "Frame time against shadowed light count (caching off)",
    "resolution": "Frame time against resolution",
    "shadow_cascades": "Cascaded sun shadows: 1 (fitted map), 2 and 4 cascades (temple, caching off)",
    "shadow_pcf": "Receiver-plane PCF: radius 0, 1 and 2 on every shadowed light (temple, caching off)",
    "temple_before_environment": "Temple before issue #14 (no environment, flat ambient, seed metal sphere), per pass: compare with the first table",
    "environment_sky": "Environment build from the sky, cube size 128 / 256 / 512 (rebuilt every frame; the 'environment build' row)",
    "environment_hdr": "Environment build from the 256x128 .hdr, cube size 128 / 256 / 512 (rebuilt every frame)",
    "gltf_load": "glTF import and load: 2CylinderEngine (Khronos sample) and a generated 1 M triangle, 200 material .glb",
    "objects_cached": "Many objects: frame against object count (generated scene, 2 meshes x 3 materials, sun + lamp shadows cached)",
    "objects_uncached": "Many objects: frame against object count, shadows re-rendered every frame",
    "objects_instancing": "Many objects: instanced batches vs one draw per object (shadows uncached)",
    "objects_submission": "Many objects: CPU culling vs GPU-driven submission (camera inside the field, about half culled; shadows uncached)",
    "lights_clustered": "Many lights: clustered lighting against light count (generated scene, 200 objects, ranges 2-5 m: more lights reach each pixel as they multiply)",
    "lights_clustered_scaled": "Many lights: clustered, ranges shrinking as 1/sqrt(N) beyond 64 lights (about as many lights reach each pixel)",
    "lights_reference": "Many lights: the reference loop (every pixel over every light), same scenes as the first table",
    "temple_lighting": "Temple: the reference loop against clustered lighting (its 5 lights; depth pre-pass on, the llvmpipe default)",
    "temple_prepass": "Temple: the opaque pass without and with the depth pre-pass (tessellated terrain not pre-passed)",
    "night_lighting": "Night market (321 lights): clustered lighting against the reference loop",
    "pbr_vs_seed": "Material cost per pixel: the seed's brick against the PBR brick with the same four maps (a wall filling the view)",
}
SHADOW_TABLES = {"shadow_cascades", "shadow_pcf"}  # where the shadow and opaque passes are what changes


def load(directory):
    out = {}
    for name in ORDER:
        path = os.path.join(directory, name + ".json")
        if os.path.exists(path):
            with open(path) as f:
                out[name] = json.load(f)
    # bench --load writes one file per model: gltf_load_*.json, gathered into one table.
    loads = sorted(f for f in os.listdir(directory) if f.startswith("gltf_load_") and f.endswith(".json"))
    if loads:
        out["gltf_load"] = []
        for f in loads:
            with open(os.path.join(directory, f)) as handle:
                out["gltf_load"].append(json.load(handle))
    return out


def load_table(entries):
    rows = ["| model | triangles | mesh instances | materials | import ms | load ms (import, materials, upload) | first load ms (+ compiles) |",
            "|---|---:|---:|---:|---:|---:|---:|"]
    for e in entries:
        l = e["load"]
        rows.append(f"| `{os.path.basename(e['scene'])}` | {l['triangles']} | {l['mesh_instances']} | {l['materials']} | {l['import_ms']:.1f} | "
                    f"{l['load_ms']:.1f} | {l['first_load_ms']:.1f} |")
    return "\n".join(rows)


def table(data):
    runs = data["runs"]
    base = runs[0]
    # The player's frame first (free-running: frames back to back, one glFinish) where the run has it (bench from
    # session 20 on), then the timed frame (glFinish around every pass).
    free = all("free_frame_ms" in r for r in runs)
    lines = (["| run | free-running frame ms | ratio | timed frame ms | heaviest passes (wall ms) |", "| --- | ---: | ---: | ---: | --- |"] if free else
             ["| run | frame ms | ratio | heaviest passes (wall ms) |", "| --- | ---: | ---: | --- |"])
    for run in runs:
        passes = sorted(run["passes"], key=lambda p: -p["wall_ms"])[:4]
        detail = ", ".join(f"{p['pass']} {p['wall_ms']:.2f}" for p in passes)
        if free:
            lines.append(f"| {run['label']} | {run['free_frame_ms']:.2f} | {run['free_frame_ms'] / base['free_frame_ms']:.3f}x | {run['frame_ms']:.2f} | {detail} |")
        else:
            lines.append(f"| {run['label']} | {run['frame_ms']:.2f} | {run['frame_ms'] / base['frame_ms']:.3f}x | {detail} |")
    return "\n".join(lines)


def shadow_table(data):
    runs = data["runs"]

    def wall(run, name):
        return next((p["wall_ms"] for p in run["passes"] if p["pass"] == name), float("nan"))

    base = runs[0]
    lines = ["| run | shadows ms | opaque ms | frame ms | shadows | opaque | frame |", "| --- | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in runs:
        lines.append(f"| {r['label']} | {wall(r, 'shadows'):.3f} | {wall(r, 'opaque'):.3f} | {r['frame_ms']:.2f} | "
                     f"{wall(r, 'shadows') / wall(base, 'shadows'):.2f}x | {wall(r, 'opaque') / wall(base, 'opaque'):.2f}x | "
                     f"{r['frame_ms'] / base['frame_ms']:.2f}x |")
    return "\n".join(lines)


def pass_table(data):
    run = data["runs"][0]
    lines = ["| pass | wall ms (median) | min..max | GPU ms (timer query) |", "| --- | ---: | ---: | ---: |"]
    for p in run["passes"]:
        lines.append(f"| {p['pass']} | {p['wall_ms']:.3f} | {p['wall_min_ms']:.2f}..{p['wall_max_ms']:.2f} | {p['gpu_ms']:.3f} |")
    lines.append(f"| **frame** (glFinish around every pass) | **{run['frame_ms']:.2f}** | | |")
    if "free_frame_ms" in run:
        lines.insert(0, f"Free-running (the player's frame: frames back to back, one glFinish): **{run['free_frame_ms']:.2f} ms**, "
                        f"of it {run['free_cpu_ms']:.2f} ms in the CPU's Renderer::render.\n")
    return "\n".join(lines)


OBJECT_TABLES = {"objects_cached", "objects_uncached", "objects_instancing", "objects_submission"}


def object_table(data):
    runs = data["runs"]
    base = runs[0]

    def wall(run, name):
        return next((p["wall_ms"] for p in run["passes"] if p["pass"] == name), float("nan"))

    lines = ["| run | objects | frame ms | ratio | CPU submission ms | shadows ms | opaque ms | opaque drawn / culled / draws |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |"]
    for r in runs:
        opaque = next((c for c in r.get("counters", []) if c["pass"] == "opaque"), None)
        counts = f"{opaque['drawn']} / {opaque['culled']} / {opaque['draws']}" if opaque else ""
        lines.append(f"| {r['label']} | {r.get('objects', '')} | {r['frame_ms']:.2f} | {r['frame_ms'] / base['frame_ms']:.2f}x | "
                     f"{r.get('submit_ms', float('nan')):.3f} | {wall(r, 'shadows'):.3f} | {wall(r, 'opaque'):.3f} | {counts} |")
    return "\n".join(lines)


LIGHT_TABLES = {"lights_clustered", "lights_clustered_scaled", "lights_reference", "temple_lighting", "night_lighting"}


def finish_log_plot(fig, ax, drawn, xlabel, title, path):
    """Log-log axes, labels and legend, written to `path`; False (and nothing written) when nothing was drawn."""
    if not drawn:
        plt.close(fig)
        return False
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("frame ms")
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    return True


def light_table(data):
    runs = data["runs"]
    base = runs[0]

    def wall(run, name):
        return next((p["wall_ms"] for p in run["passes"] if p["pass"] == name), float("nan"))

    lines = ["| run | lights | frame ms | ratio | light assignment ms | opaque ms | listed / most in a cluster / clusters over capacity |",
             "| --- | ---: | ---: | ---: | ---: | ---: | --- |"]
    for r in runs:
        l = r.get("lighting", {})
        clusters = f"{l.get('listed', 0)} / {l.get('most_in_cluster', 0)} / {l.get('overflowing', 0)}" if l.get("clustered") else "(reference loop)"
        assign = wall(r, "light clusters") if l.get("clustered") else wall(r, "lights")
        lines.append(f"| {r['label']} | {l.get('lights', '')} | {r['frame_ms']:.2f} | {r['frame_ms'] / base['frame_ms']:.2f}x | {assign:.3f} | "
                     f"{wall(r, 'opaque'):.3f} | {clusters} |")
    return "\n".join(lines)


def plot_lights(devices, path):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    drawn = False
    styles = {"lights_clustered": ("-o", "clustered"), "lights_clustered_scaled": ("-^", "clustered, ranges ~ 1/sqrt(N)"),
              "lights_reference": ("--s", "reference loop")}
    for label, data in devices:
        for name, (style, what) in styles.items():
            if name not in data:
                continue
            runs = data[name]["runs"]
            ax.plot([r["lighting"]["lights"] for r in runs], [r["frame_ms"] for r in runs], style,
                    label=f"{label} {data[name]['width']}x{data[name]['height']}, {what}")
            drawn = True
    return finish_log_plot(fig, ax, drawn, "lights", "Frame time against light count (generated scene, 200 objects)", path)


def plot_objects(devices, path):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    drawn = False
    for label, data in devices:
        for name, style in (("objects_cached", "-o"), ("objects_uncached", "--s")):
            if name not in data:
                continue
            runs = data[name]["runs"]
            ax.plot([r["objects"] for r in runs], [r["frame_ms"] for r in runs], style, label=f"{label} {data[name]['width']}x{data[name]['height']}, "
                    + ("shadows cached" if name == "objects_cached" else "shadows every frame"))
            drawn = True
    return finish_log_plot(fig, ax, drawn, "objects", "Frame time against object count (generated scene)", path)


def plot(devices, path):
    fig, axes = plt.subplots(1, len(devices), figsize=(7 * len(devices), 5), squeeze=False)
    for ax, (label, data) in zip(axes[0], devices):
        if "temple_passes" not in data:
            continue
        run = data["temple_passes"]["runs"][0]
        names = [p["pass"] for p in run["passes"] if p["wall_ms"] > 0.001]
        values = [p["wall_ms"] for p in run["passes"] if p["wall_ms"] > 0.001]
        ax.barh(names[::-1], values[::-1], color="#4a7ab0")
        ax.set_xlabel("wall ms per pass (glFinish around each)")
        ax.set_title(f"{label}\n{data['temple_passes']['device']} at {data['temple_passes']['width']}x{data['temple_passes']['height']}",
                     fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main():
    dirs = sys.argv[1:]
    devices = [(os.path.basename(d.rstrip("/")), load(d)) for d in dirs]
    os.makedirs("docs/images", exist_ok=True)
    plot(devices, "docs/images/bench_passes.png")
    objects_plot = plot_objects(devices, "docs/images/bench_objects.png")
    lights_plot = plot_lights(devices, "docs/images/bench_lights.png")
    out = ["# Benchmarks", "",
           f"Generated by `scripts/bench_report.sh` on {datetime.date.today()} from the JSON in "
           + ", ".join(f"`{d}`" for d in dirs) + ". Every comparison ran in one process on one device; wall times put "
           "`glFinish` around each pass (llvmpipe's `GL_TIME_ELAPSED` is not meaningful; on NVIDIA both columns are).", "",
           "![Per-pass time of the temple scene](images/bench_passes.png)", ""]
    if objects_plot:
        out += ["![Frame time against object count](images/bench_objects.png)", ""]
    if lights_plot:
        out += ["![Frame time against light count](images/bench_lights.png)", ""]
    for label, data in devices:
        if not data:
            continue
        first = next(v for v in data.values() if isinstance(v, dict))
        out += [f"## {label}: {first['vendor']} {first['device']} ({first['version']})", "",
                f"Resolution {first['width']}x{first['height']} unless the comparison varies it; {first['frames']} measured frames each.", ""]
        for name in ORDER:
            if name not in data:
                continue
            body = load_table(data[name]) if name == "gltf_load" else pass_table(data[name]) if name in ("temple_passes", "temple_before_environment") else shadow_table(data[name]) if name in SHADOW_TABLES else object_table(data[name]) if name in OBJECT_TABLES else light_table(data[name]) if name in LIGHT_TABLES else table(data[name])
            out += [f"### {TITLES[name]}", "", body, ""]
    notes = "docs/benchmarks_notes.md"
    if os.path.exists(notes):
        with open(notes) as f:
            out += [f.read()]
    with open("docs/benchmarks.md", "w") as f:
        f.write("\n".join(out) + "\n")
    print("wrote docs/benchmarks.md and docs/images/bench_passes.png")


if __name__ == "__main__":
    main()
