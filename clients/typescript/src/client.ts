// A thin typed wrapper over openapi-fetch for the Seafast API.
//
// Every type comes from `schema.d.ts`, which `npm run generate` writes from the committed
// `openapi/openapi.json`; nothing here restates a field. A call returns the 200 body typed by
// the document, or throws a `ProblemError` carrying the RFC 9457 problem document the server
// answered with (422 with a JSON pointer per offending field, 503 with Retry-After, ...).

import createClient, { type Client, type ClientOptions } from "openapi-fetch";
import type { components, paths } from "./schema.js";

export type Schemas = components["schemas"];
export type AnalysisRequest = Schemas["AnalysisRequest"];
export type AnalysisResponse = Schemas["AnalysisResponse"];
export type AccelerationRequest = Schemas["AccelerationRequest"];
export type AccelerationResponse = Schemas["AccelerationResponse"];
export type LimitsRequest = Schemas["LimitsRequest"];
export type LimitsResponse = Schemas["LimitsResponse"];
export type RuleSetsResponse = Schemas["RuleSetsResponse"];
export type Health = Schemas["Health"];
export type Problem = Schemas["Problem"];

/** A non-2xx answer. `problem` is the problem document, when the body was one. */
export class ProblemError extends Error {
  readonly status: number;
  readonly problem: Problem | undefined;
  readonly body: unknown;

  constructor(response: Response, body: unknown) {
    const problem = isProblem(body) ? body : undefined;
    const fields = problem?.errors?.map((e) => `${e.pointer}: ${e.message}`).join("; ");
    super(
      problem
        ? `${problem.status} ${problem.title}: ${problem.detail}${fields ? ` (${fields})` : ""}`
        : `HTTP ${response.status} from ${response.url}`,
    );
    this.name = "ProblemError";
    this.status = response.status;
    this.problem = problem;
    this.body = body;
  }
}

function isProblem(body: unknown): body is Problem {
  if (typeof body !== "object" || body === null) return false;
  const b = body as Record<string, unknown>;
  return typeof b.type === "string" && typeof b.title === "string" && typeof b.status === "number";
}

type Answer<T> = { data?: T; error?: unknown; response: Response };

function unwrap<T>({ data, error, response }: Answer<T>): T {
  if (!response.ok || data === undefined) throw new ProblemError(response, error);
  return data;
}

export interface SeafastClient {
  /** POST /v1/analyses (createAnalysis). */
  analyse(body: AnalysisRequest): Promise<AnalysisResponse>;
  /** POST /v1/accelerations (createAccelerations). */
  accelerations(body: AccelerationRequest): Promise<AccelerationResponse>;
  /** POST /v1/limits (createLimits). */
  limits(body: LimitsRequest): Promise<LimitsResponse>;
  /** GET /v1/rule-sets (getRuleSets). */
  ruleSets(): Promise<RuleSetsResponse>;
  /** GET /healthz (getHealth). */
  health(): Promise<Health>;
  /** The underlying openapi-fetch client, for anything not wrapped here. */
  readonly raw: Client<paths>;
}

/** `baseUrl` is the server's origin, e.g. `http://127.0.0.1:8080`. */
export function createSeafastClient(
  baseUrl: string,
  options: Omit<ClientOptions, "baseUrl"> = {},
): SeafastClient {
  const raw = createClient<paths>({ ...options, baseUrl });
  return {
    raw,
    analyse: async (body) => unwrap(await raw.POST("/v1/analyses", { body })),
    accelerations: async (body) => unwrap(await raw.POST("/v1/accelerations", { body })),
    limits: async (body) => unwrap(await raw.POST("/v1/limits", { body })),
    ruleSets: async () => unwrap(await raw.GET("/v1/rule-sets")),
    health: async () => unwrap(await raw.GET("/healthz")),
  };
}
