#!/usr/bin/env node
// The Python lint: Ruff (its WebAssembly build, pinned in package.json; scripts/install-deps.sh
// installs it) over the files given, or over every tracked .py file without arguments. Rules:
// pycodestyle's errors and warnings and pyflakes (E, W, F: unused and undefined names) at 100
// columns, the C++'s limit (.clang-format); `# noqa: CODE` silences one line. Prints
// "path:line:column: CODE message" per finding and exits 1 when there is one.
//
//   node scripts/ruff/lint.js [file.py ...]
'use strict';
const { execFileSync } = require('child_process');
const fs = require('fs');
const path = require('path');

let ruff;
try {
  ruff = require('@astral-sh/ruff-wasm-nodejs');
} catch (e) {
  console.error(`lint.js: Ruff is not installed (${e.code}); run scripts/install-deps.sh, ` +
                'or: npm ci --prefix scripts/ruff');
  process.exit(2);
}

const root = path.resolve(__dirname, '..', '..');
const files = process.argv.length > 2
  ? process.argv.slice(2)
  : execFileSync('git', ['ls-files', '*.py'], { cwd: root, encoding: 'utf8' })
      .split('\n').filter(Boolean).map((f) => path.join(root, f));
const workspace = new ruff.Workspace({ 'line-length': 100, lint: { select: ['E', 'F', 'W'] } },
                                     ruff.PositionEncoding.Utf16);
let findings = 0;
for (const file of files) {
  for (const d of workspace.check(fs.readFileSync(file, 'utf8'))) {
    const at = d.start_location;
    console.log(`${path.relative(root, file)}:${at.row}:${at.column}: ${d.code} ${d.message}`);
    ++findings;
  }
}
console.log(`ruff ${ruff.Workspace.version()}: ${files.length} files, ${findings} findings`);
process.exitCode = findings ? 1 : 0;
