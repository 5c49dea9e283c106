// Drives the Swagger UI that the server serves at /docs/, in Debian's headless Chromium, as a
// person would: for every POST operation of the document it reads (/openapi.json), expand the
// operation, click "Try it out", then "Execute" with the default example, and require that
//   - the browser sent exactly one POST, to that operation's own path (the three POSTs once
//     shared the operationId `create`, and Execute sent every body to one endpoint),
//   - its body is one of the operation's examples,
//   - the server answered 200 and Swagger UI shows 200 and that request URL.
// Swagger UI's error panel (e.g. a $ref it cannot resolve) fails the check too.
//
//   node check.mjs BASE_URL            e.g. node check.mjs http://127.0.0.1:18080
//
// CHROMIUM overrides /usr/bin/chromium. SEAFAST_OPENAPI=FILE makes the page read that document
// instead of the server's /openapi.json (to see the check fail on a broken document), and
// SCREENSHOTS=DIR keeps a picture of each executed operation. One line per operation; exit 1 on
// any failure.

import { mkdtemp, readFile, rm } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { isDeepStrictEqual } from "node:util";
import { chromium } from "playwright-core";

const base = (process.argv[2] ?? process.env.SEAFAST_URL ?? "").replace(/\/$/, "");
if (!base) {
  console.error("usage: node check.mjs BASE_URL");
  process.exit(2);
}
const executablePath = process.env.CHROMIUM ?? "/usr/bin/chromium";
const OP_TIMEOUT_MS = 30_000;

const failures = [];
const fail = (line) => {
  failures.push(line);
  console.log(`swagger: FAIL ${line}`);
};

function withTimeout(promise, ms, what) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${what}: no result within ${ms / 1000} s`)), ms);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

const documentOverride = process.env.SEAFAST_OPENAPI
  ? await readFile(process.env.SEAFAST_OPENAPI, "utf8")
  : undefined;
const screenshots = process.env.SCREENSHOTS;

let openapi;
if (documentOverride) {
  openapi = JSON.parse(documentOverride);
} else {
  const documentResponse = await fetch(`${base}/openapi.json`);
  if (!documentResponse.ok) {
    console.error(`swagger: GET ${base}/openapi.json answered ${documentResponse.status}`);
    process.exit(1);
  }
  openapi = await documentResponse.json();
}
const posts = Object.entries(openapi.paths)
  .filter(([, item]) => item.post)
  .map(([path, item]) => ({
    path,
    operationId: item.post.operationId,
    examples: Object.entries(item.post.requestBody?.content?.["application/json"]?.examples ?? {}),
  }));
if (posts.length === 0) {
  console.error("swagger: the document has no POST operation");
  process.exit(1);
}

// A fresh, empty profile, and no background traffic: the machine's network is closed.
const profile = await mkdtemp(join(tmpdir(), "seafast-swagger-"));
const context = await chromium.launchPersistentContext(profile, {
  executablePath,
  headless: true,
  args: [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
  ],
  viewport: { width: 1400, height: 1000 },
});

try {
  const page = context.pages()[0] ?? (await context.newPage());
  page.setDefaultTimeout(OP_TIMEOUT_MS);
  const pageErrors = [];
  page.on("pageerror", (e) => pageErrors.push(e.message));

  // Every request the page makes, to see where each Execute really went.
  const requests = [];
  page.on("request", (r) => requests.push(r));
  if (documentOverride) {
    await page.route(`${base}/openapi.json`, (route) =>
      route.fulfill({ status: 200, contentType: "application/json", body: documentOverride }),
    );
  }

  const started = Date.now();
  await page.goto(`${base}/docs/`, { waitUntil: "load" });
  await page.locator(".opblock").first().waitFor({ state: "visible" });
  console.log(`swagger: /docs/ rendered ${await page.locator(".opblock").count()} operations (${((Date.now() - started) / 1000).toFixed(1)} s)`);

  const errorsPanel = page.locator(".swagger-ui .errors-wrapper");
  if (await errorsPanel.count()) {
    fail(`Swagger UI shows errors: ${(await errorsPanel.innerText()).replace(/\s+/g, " ").slice(0, 500)}`);
  }

  for (const op of posts) {
    const label = `POST ${op.path} (${op.operationId})`;
    const t0 = Date.now();
    try {
      const line = await withTimeout(execute(page, requests, op), OP_TIMEOUT_MS, label);
      if (screenshots) {
        await page
          .locator(".opblock.opblock-post")
          .filter({ has: page.locator(`.opblock-summary-path[data-path="${op.path}"]`) })
          .screenshot({ path: join(screenshots, `${op.operationId}.png`) });
      }
      console.log(`swagger: ok ${label} -> ${line} (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
    } catch (e) {
      fail(`${label}: ${e.message.split("\n")[0]}`);
    }
  }
  for (const message of pageErrors) fail(`page error: ${message}`);
} finally {
  await context.close();
  await rm(profile, { recursive: true, force: true });
}

if (failures.length) {
  console.log(`swagger: ${failures.length} check(s) failed`);
  process.exit(1);
}
console.log(`swagger: ${posts.length} POST operations executed from Swagger UI, each to its own endpoint`);

async function execute(page, requests, op) {
  // The operation's block, found by the path it shows (what a person reads), not by its id.
  const block = page
    .locator(".opblock.opblock-post")
    .filter({ has: page.locator(`.opblock-summary-path[data-path="${op.path}"]`) });
  if ((await block.count()) !== 1) throw new Error(`${await block.count()} Swagger UI blocks show POST ${op.path}`);

  if (!(await block.locator(".opblock-body").count())) {
    await block.locator(".opblock-summary").first().click();
  }
  await block.locator("button.try-out__btn").click();
  const executeButton = block.locator("button.execute");
  await executeButton.waitFor({ state: "visible" });

  const before = requests.length;
  const answered = page.waitForResponse((r) => r.request().method() === "POST");
  await executeButton.click();
  const response = await answered;

  const sent = requests.slice(before).filter((r) => r.method() === "POST");
  if (sent.length !== 1) {
    throw new Error(`Execute sent ${sent.length} POSTs: ${sent.map((r) => r.url()).join(", ")}`);
  }
  const request = sent[0];
  const url = new URL(request.url());
  if (url.origin !== new URL(base).origin || url.pathname !== op.path) {
    throw new Error(`Execute sent the body to ${request.url()}, not ${base}${op.path}`);
  }
  let body;
  try {
    body = JSON.parse(request.postData() ?? "");
  } catch {
    throw new Error(`the request body is not JSON: ${(request.postData() ?? "").slice(0, 200)}`);
  }
  const example = op.examples.find(([, e]) => isDeepStrictEqual(e.value, body));
  if (op.examples.length && !example) {
    throw new Error(`the request body is none of the examples ${op.examples.map(([n]) => n).join(", ")}`);
  }
  if (response.status() !== 200) {
    throw new Error(`the server answered ${response.status()}: ${(await response.text()).slice(0, 300)}`);
  }

  // What Swagger UI shows: the live response's status and the request URL.
  const status = block.locator(".live-responses-table .response .response-col_status").first();
  await status.waitFor({ state: "visible" });
  const shownStatus = (await status.innerText()).trim();
  if (!/^200\b/.test(shownStatus)) throw new Error(`Swagger UI shows status ${shownStatus}`);
  const shownUrl = (await block.locator(".request-url pre").first().innerText()).trim();
  if (shownUrl !== `${base}${op.path}`) throw new Error(`Swagger UI shows the request URL ${shownUrl}`);

  return `${request.method()} ${url.pathname}, 200, example ${example ? example[0] : "(none in the document)"}`;
}
