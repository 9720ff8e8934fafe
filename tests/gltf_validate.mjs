// Runs the Khronos glTF validator (npm package gltf-validator) on each file given and exits
// non-zero if any file has an error or cannot be read. Warnings and hints are printed but do
// not fail: the requirement is zero errors.
//
//   node tests/gltf_validate.mjs FILE.glb [FILE.gltf ...]
//
// For .gltf files, external buffers and images are resolved relative to the file.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import process from 'node:process';
import { validateBytes, version } from 'gltf-validator';

const SEVERITY = ['error', 'warning', 'info', 'hint'];

async function validateFile(file) {
    const bytes = new Uint8Array(await readFile(file));
    const report = await validateBytes(bytes, {
        uri: path.basename(file),
        maxIssues: 0,
        writeTimestamp: false,
        externalResourceFunction: async (uri) =>
            new Uint8Array(await readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)))),
    });
    const issues = report.issues;
    for (const m of issues.messages) {
        if (m.severity > 1) continue;  // infos and hints would drown the errors
        console.log(`  ${SEVERITY[m.severity]} ${m.code} at ${m.pointer ?? '(file)'}: ${m.message}`);
    }
    return issues;
}

async function main(files) {
    if (files.length === 0) {
        console.error('usage: node tests/gltf_validate.mjs FILE.glb [FILE...]');
        return 2;
    }
    let failed = 0;
    for (const file of files) {
        try {
            const issues = await validateFile(file);
            const ok = issues.numErrors === 0;
            if (!ok) failed++;
            console.log(`${ok ? 'ok  ' : 'FAIL'} ${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
                        `${issues.numInfos} infos, ${issues.numHints} hints`);
        } catch (e) {
            failed++;
            console.log(`FAIL ${file}: ${e instanceof Error ? e.message : String(e)}`);
        }
    }
    console.log(`glTF validator ${version()}: ${files.length - failed} passed, ${failed} failed`);
    return failed === 0 ? 0 : 1;
}

process.exitCode = await main(process.argv.slice(2));
