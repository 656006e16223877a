// Runs the Khronos glTF validator over every file named on the command line and prints each
// report: counts, then every message with its severity, code and JSON pointer.
// Exit status: 0 when no file has errors, 1 when one does, 2 on bad usage or a missing
// validator. Warnings, infos and hints are printed but allowed (scenes/README.md lists the
// ones our scenes are expected to produce, and why).
//
// The scenes are self-contained (buffers and images are data: URIs), so the external
// resource function refuses everything: a scene that points at a file is an error here.

import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';

const require = createRequire(import.meta.url);
let validator;
try {
    validator = require('gltf-validator');
} catch (e) {
    console.error(`validate.mjs: cannot load the gltf-validator package (${e.code ?? e.message}):`);
    console.error('tools/gltf-validator/node_modules is missing or incomplete.');
    console.error('Run tools/setup.sh (it runs npm ci in tools/gltf-validator).');
    process.exit(2);
}

const severityNames = ['error', 'warning', 'info', 'hint'];

async function validateFile(file) {
    const bytes = new Uint8Array(await readFile(file));
    const report = await validator.validateBytes(bytes, {
        uri: path.basename(file),
        format: 'gltf',
        maxIssues: 0,  // unlimited: every message is printed
        writeTimestamp: false,
        externalResourceFunction: (uri) =>
            Promise.reject(new Error(`external resource "${uri}" refused: scenes must be self-contained`)),
    });
    const issues = report.issues;
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
                `${issues.numInfos} infos, ${issues.numHints} hints`);
    for (const m of issues.messages) {
        const where = m.pointer ?? (m.offset !== undefined ? `offset ${m.offset}` : '');
        console.log(`  ${severityNames[m.severity] ?? m.severity} ${m.code} ${where}: ${m.message}`);
    }
    return issues.numErrors;
}

const files = process.argv.slice(2);
if (files.length === 0) {
    console.error('usage: node validate.mjs FILE.gltf...');
    process.exit(2);
}
console.log(`glTF validator ${validator.version()}`);
let failed = 0;
for (const file of files) {
    try {
        if (await validateFile(file) > 0) {
            ++failed;
        }
    } catch (e) {
        console.log(`${file}: validation failed: ${e}`);
        ++failed;
    }
}
if (failed > 0) {
    console.log(`${failed} of ${files.length} files have errors`);
    process.exit(1);
}
console.log(`all ${files.length} files pass (no errors)`);
