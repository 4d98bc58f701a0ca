#!/usr/bin/env node
// Validates one glTF 2.0 file (.glb or .gltf) with the Khronos glTF validator and prints every
// issue, then one summary line the tests read:
//     FILE: errors N, warnings N, infos N, hints N
// Exit status: 0 no errors (warnings, infos and hints are printed but do not fail), 1 errors,
// 2 a usage problem, an unreadable file, or a file the validator cannot even parse as glTF.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const severities = ['error', 'warning', 'info', 'hint'];

async function main(args) {
  if (args.length !== 1) {
    console.error('usage: validate.mjs FILE.glb|FILE.gltf');
    return 2;
  }
  const file = args[0];
  let bytes;
  try {
    bytes = new Uint8Array(await readFile(file));
  } catch (error) {
    console.error(`${file}: cannot read: ${error.message}`);
    return 2;
  }
  let report;
  try {
    report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      maxIssues: 0,
      writeTimestamp: false,
      // A .gltf's buffers and images are checked too, read beside the file.
      externalResourceFunction: (uri) => readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
    });
  } catch (error) {
    console.error(`${file}: the validator could not read it: ${error}`);
    return 2;
  }
  const issues = report.issues;
  for (const m of issues.messages) console.log(`  ${severities[m.severity] ?? m.severity} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  console.log(`${file}: errors ${issues.numErrors}, warnings ${issues.numWarnings}, infos ${issues.numInfos}, hints ${issues.numHints}`);
  return issues.numErrors === 0 ? 0 : 1;
}

process.exitCode = await main(process.argv.slice(2));
