// Runs the Khronos glTF validator on each file named on the command line
// and prints one JSON line per file: its name, and the counts and messages
// of errors, warnings, infos and hints. tests/export_gltf.rs reads them.
import { readFile } from "node:fs/promises";
import { validateBytes } from "gltf-validator";

for (const path of process.argv.slice(2)) {
  const bytes = new Uint8Array(await readFile(path));
  const report = await validateBytes(bytes, {
    uri: path,
    maxIssues: 50,
    // A .gltf embeds its buffer as a data URI; nothing external to load.
    externalResourceFunction: (uri) =>
      Promise.reject(new Error(`unexpected external resource ${uri}`)),
  });
  const issues = report.issues;
  console.log(
    JSON.stringify({
      file: path,
      errors: issues.numErrors,
      warnings: issues.numWarnings,
      infos: issues.numInfos,
      hints: issues.numHints,
      messages: issues.messages.map((m) => `${m.severity} ${m.code} ${m.pointer ?? ""}: ${m.message}`),
      animations: report.info?.animationCount,
      skins: report.info?.hasSkins,
    }),
  );
}
