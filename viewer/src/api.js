// Requests to the service. The API key, when the server asks for one (a 401), is asked for once
// in the page and kept in sessionStorage: it lives as long as the tab and is never written to
// localStorage, a cookie or the URL.

const KEY = "sensorsim.apiKey";

/** An error answer of the service: HTTP status and its JSON {error, detail, field}. */
export class ApiError extends Error {
  constructor(status, problem) {
    const where = problem.field ? ` [${problem.field}]` : "";
    super(`${status} ${problem.error}${where}: ${problem.detail}`);
    this.status = status;
    this.problem = problem;
  }
}

export class Api {
  /** askKey(message) -> Promise<string|null>: shows the key form (null: the user gave up). */
  constructor(askKey) {
    this.askKey = askKey;
  }

  get key() {
    return sessionStorage.getItem(KEY);
  }

  /** fetch(path) with the key; on a 401 asks for the key and tries again. */
  async fetch(path, options = {}) {
    for (;;) {
      const headers = new Headers(options.headers ?? {});
      if (this.key) headers.set("X-API-Key", this.key);
      const response = await fetch(path, { ...options, headers });
      if (response.status !== 401) {
        if (!response.ok) throw await errorOf(response);
        return response;
      }
      const problem = (await errorOf(response)).problem;
      const key = await this.askKey(problem.detail);
      if (key === null) throw new ApiError(401, problem);
      sessionStorage.setItem(KEY, key);
    }
  }

  async json(path, options = {}) {
    return (await this.fetch(path, options)).json();
  }

  async postJson(path, body) {
    return this.fetch(path, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
  }
}

async function errorOf(response) {
  const text = await response.text();
  try {
    const problem = JSON.parse(text);
    if (problem && typeof problem.error === "string") return new ApiError(response.status, problem);
  } catch (_) {
    // not JSON: a proxy's page, say; shown as it is below
  }
  return new ApiError(response.status, { error: "http_error", detail: text.slice(0, 300), field: null });
}
