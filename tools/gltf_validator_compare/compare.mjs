// Runs the Khronos glTF-Validator and Tessera's `validate --json` on every .gltf/.glb of a corpus and prints a
// table: each tool's verdict (errors, warnings, the first message) and whether they agree on "loads" (no error).
// Disagreements are what to look at: an error the Khronos validator finds that Tessera accepts is a check the
// preflight may lack; an error only Tessera reports is either a limit of the engine (said so in its message) or
// too strict a check.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

const args = process.argv.slice(2);
let jsonOut = null;
const inputs = [];
for (let i = 0; i < args.length; ++i) {
    if (args[i] === '--json') jsonOut = args[++i];
    else inputs.push(args[i]);
}
const defaults = ['tests/data/fuzz/gltf', 'tests/data/models/khronos', 'data/models', '../shared/gltf-samples', '/usr/share/assimp/models/glTF2'];
const roots = (inputs.length ? inputs : defaults).filter((p) => fs.existsSync(p));

function collect(p, out) {
    const stat = fs.statSync(p);
    if (stat.isDirectory()) {
        for (const name of fs.readdirSync(p).sort()) collect(path.join(p, name), out);
    } else if (/\.(gltf|glb)$/i.test(p) && stat.size < 50 * 1024 * 1024) {
        out.push(p);
    }
}
const files = [];
for (const r of roots) collect(r, files);

async function khronos(file) {
    const bytes = new Uint8Array(fs.readFileSync(file));
    try {
        const report = await validator.validateBytes(bytes, {
            uri: path.basename(file),
            maxIssues: 50,
            externalResourceFunction: (uri) => new Promise((resolve, reject) => {
                const target = path.resolve(path.dirname(file), decodeURIComponent(uri));
                fs.readFile(target, (error, data) => (error ? reject(error.toString()) : resolve(new Uint8Array(data))));
            }),
        });
        const first = report.issues.messages.find((m) => m.severity === 0);
        return { errors: report.issues.numErrors, warnings: report.issues.numWarnings, first: first ? `${first.code} ${first.pointer ?? ''}: ${first.message}` : '' };
    } catch (error) {
        return { errors: 1, warnings: 0, first: `validator failed: ${error}` };
    }
}

function tessera(file) {
    let text;
    try {
        text = execFileSync('build/bin/validate', ['--json', '--allow-root', path.dirname(path.resolve(file)), file], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] });
    } catch (error) {
        text = error.stdout; // exit 1 on errors; the report is still printed
    }
    const report = JSON.parse(text);
    const first = report.diagnostics.find((d) => d.severity === 'error');
    return { errors: report.errors, warnings: report.warnings, first: first ? first.message : '' };
}

const rows = [];
for (const file of files) {
    const k = await khronos(file);
    const t = tessera(file);
    rows.push({ file, khronos: k, tessera: t, agree: (k.errors === 0) === (t.errors === 0) });
}
const cut = (s, n) => (s.length > n ? s.slice(0, n - 1) + '~' : s);
console.log(`${'file'.padEnd(60)} ${'khronos'.padEnd(9)} ${'tessera'.padEnd(9)} agree`);
for (const r of rows)
    console.log(`${cut(r.file, 60).padEnd(60)} ${`${r.khronos.errors}e ${r.khronos.warnings}w`.padEnd(9)} ${`${r.tessera.errors}e ${r.tessera.warnings}w`.padEnd(9)} ${r.agree ? 'yes' : 'NO'}`);
const disagree = rows.filter((r) => !r.agree);
console.log(`\n${rows.length} files, verdicts agree on ${rows.length - disagree.length}`);
for (const r of disagree) {
    console.log(`\n${r.file}`);
    console.log(`  khronos: ${r.khronos.first || 'no error'}`);
    console.log(`  tessera: ${r.tessera.first || 'no error'}`);
}
if (jsonOut) fs.writeFileSync(jsonOut, JSON.stringify(rows, null, 1));
