// Posts the paper's worked case (openapi/examples/paper-21000teu.json) to POST /v1/analyses and
// prints, per cargo item of the summary, its verdict and the trend that governs it.
//
//   npx tsx examples/governing.ts [BASE_URL] [REQUEST_FILE]
//
// BASE_URL defaults to $SEAFAST_URL, then http://127.0.0.1:8080. One line per cargo item:
//   <cargo_id> <pass|fail> <trend> <label> <utilization> <unit>
// or `<cargo_id> <pass|fail> none` when no direct load case governs (only CSS cases).

import { readFile } from "node:fs/promises";
import { fileURLToPath } from "node:url";
import { createSeafastClient, ProblemError, type AnalysisRequest } from "../src/client.js";

const baseUrl = process.argv[2] ?? process.env.SEAFAST_URL ?? "http://127.0.0.1:8080";
const requestFile =
  process.argv[3] ??
  fileURLToPath(new URL("../../../openapi/examples/paper-21000teu.json", import.meta.url));

const body = JSON.parse(await readFile(requestFile, "utf8")) as AnalysisRequest;
const api = createSeafastClient(baseUrl);

try {
  const analysis = await api.analyse(body);
  for (const item of analysis.summary) {
    const g = item.governing;
    if (g == null) {
      console.log(`${item.cargo_id} ${item.verdict} none`);
      continue;
    }
    const utilization = typeof g.utilization === "number" ? g.utilization.toFixed(3) : "n/a";
    console.log(`${item.cargo_id} ${item.verdict} ${g.trend} ${g.label} ${utilization} ${g.unit}`);
  }
} catch (e) {
  if (e instanceof ProblemError) {
    console.error(`governing: ${e.message}`);
    if (e.problem) console.error(JSON.stringify(e.problem, null, 2));
    process.exit(1);
  }
  throw e;
}
