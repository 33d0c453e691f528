// dpcap dashboard: a small vanilla-JS app over the REST API (/api/v1), hash-routed:
//   #/jobs                     jobs with live progress, the submission form
//   #/jobs/{id}                a sweep (polar, grid, compare, downloads), a scenario (figures) or a
//                              Level 3 study (polars beside Level 1, searches)
//   #/jobs/{id}/cases/{case}   one case of a sweep (figures), one search of a study (footprint)
//   #/vessels, #/vessels/{name}[?revision=N]
"use strict";

(() => {
  const API = "/api/v1";
  const TERMINAL = ["done", "failed", "cancelled"];
  // A browser opens at most 6 HTTP/1.1 connections per host and every event stream keeps one:
  // follow at most this many jobs at once so that the page's other requests still get through.
  const MAX_STREAMS = 4;

  // ---------------------------------------------------------------- HTTP

  class ApiError extends Error {
    constructor(status, problem) {
      const detail = problem && typeof problem === "object" ? problem.detail || problem.title : String(problem || "");
      super(`HTTP ${status}: ${detail}`);
      this.status = status;
      this.problem = problem;
    }
  }

  function token() {
    return sessionStorage.getItem("dpcap-token") || "";
  }

  // JSON from the API; a problem+json answer is thrown as an ApiError.
  async function api(path, method = "GET", body) {
    const headers = { Accept: "application/json" };
    if (body !== undefined) headers["Content-Type"] = "application/json";
    if (method !== "GET" && token()) headers.Authorization = `Bearer ${token()}`;
    const url = path.startsWith("/") ? path : `${API}/${path}`;
    const response = await fetch(url, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
    const text = await response.text();
    let doc = null;
    try {
      doc = text ? JSON.parse(text) : null;
    } catch (_) {
      doc = text;
    }
    if (!response.ok) throw new ApiError(response.status, doc);
    return doc;
  }

  // ---------------------------------------------------------------- DOM helpers

  function h(tag, attrs, ...children) {
    const el = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (v === undefined || v === null || v === false) continue;
      if (k === "class") el.className = v;
      else if (k.startsWith("on")) el.addEventListener(k.slice(2), v);
      else el.setAttribute(k, v === true ? "" : v);
    }
    for (const c of children.flat(Infinity)) {
      if (c === null || c === undefined || c === false) continue;
      el.append(c instanceof Node ? c : String(c));
    }
    return el;
  }

  // Element.append without the nulls of optional parts (append would print them).
  const add = (el, ...children) => el.append(...children.flat(Infinity).filter((c) => c !== null && c !== undefined && c !== false));

  // fixed decimals, without the "-0.00" of tiny negative differences
  const fmt = (x, digits = 2) =>
    x === null || x === undefined || Number.isNaN(x) ? "–" : (+x).toFixed(digits).replace(/^-(0\.?0*)$/, "$1");
  const when = (s) => (s ? s.replace("T", " ").replace(/\.\d+/, "").replace("Z", " UTC") : "–");
  const jobLink = (id) => h("a", { href: `#/jobs/${id}` }, `job ${id}`);

  function facts(pairs) {
    return h("dl", { class: "facts" }, pairs.filter(Boolean).map(([k, v]) => [h("dt", {}, k), h("dd", {}, v)]));
  }

  function table(caption, head, rows, attrs) {
    return h("table", attrs || {}, caption ? h("caption", {}, caption) : null,
      h("thead", {}, h("tr", {}, head.map((c) => h("th", { scope: "col" }, c)))),
      h("tbody", {}, rows));
  }

  // A problem+json as a list of the fields it names.
  function problemBox(e) {
    const p = e instanceof ApiError ? e.problem : null;
    const errors = p && Array.isArray(p.errors) ? p.errors : [];
    return h("div", { class: "problem", role: "alert" },
      h("p", {}, e instanceof ApiError ? `${p && p.title ? p.title : "error"} (HTTP ${e.status}): ${p && p.detail ? p.detail : ""}` : String(e.message || e)),
      errors.length ? h("ul", {}, errors.map((x) => h("li", {}, h("code", {}, x.field), ": ", x.reason))) : null);
  }

  function flash(message, isError) {
    const s = document.getElementById("status");
    s.className = isError ? "error" : "";
    s.replaceChildren(message);
  }

  // Goes to another page and shows `message` there (a route change clears the status line).
  let nextFlash = null;
  function navigate(hash, message) {
    nextFlash = message;
    location.hash = hash;
  }

  // ---------------------------------------------------------------- pages' life cycle

  let leaving = []; // what the current page must stop when the route changes (streams, timers)
  const onLeave = (fn) => leaving.push(fn);

  // Plotly only into a div that is still on the page (the route may have changed meanwhile).
  function plot(div, figure) {
    if (!div.isConnected) return;
    // a figure of stacked panels is taller than the CSS minimum: give its div that height, or
    // the responsive layout squeezes it into the div and the next figure overlaps it
    if (figure.layout.height) div.style.height = `${figure.layout.height}px`;
    Plotly.react(div, figure.data, figure.layout, { responsive: true, displaylogo: false });
  }

  // Follows job event streams (`progress`, then `end`), at most MAX_STREAMS at a time; the
  // others wait for a free stream.
  class Follower {
    constructor(onDoc) {
      this.onDoc = onDoc;
      this.open = new Map();
      this.waiting = [];
      onLeave(() => this.close());
    }
    follow(id) {
      if (this.open.has(id) || this.waiting.includes(id)) return;
      if (this.open.size < MAX_STREAMS) this.start(id);
      else this.waiting.push(id);
    }
    start(id) {
      const source = new EventSource(`${API}/jobs/${id}/events`);
      const handle = (e) => this.onDoc(JSON.parse(e.data));
      source.addEventListener("progress", handle);
      source.addEventListener("end", (e) => {
        handle(e);
        this.stop(id);
      });
      this.open.set(id, source);
    }
    stop(id) {
      const source = this.open.get(id);
      if (source) source.close();
      this.open.delete(id);
      const next = this.waiting.shift();
      if (next !== undefined) this.start(next);
    }
    close() {
      for (const s of this.open.values()) s.close();
      this.open.clear();
      this.waiting = [];
    }
  }

  function progressCell(job) {
    const { done, total } = job.progress;
    const pct = total ? Math.floor((100 * done) / total) : 100;
    return h("span", { class: "progress" },
      h("progress", { max: String(total || 1), value: String(done), "aria-label": `job ${job.id} progress` }),
      " ", h("span", { class: "progress-text" }, `${done} / ${total} (${pct} %)`));
  }

  const statusCell = (job) => h("span", { class: `status status-${job.status}` }, job.status);

  function describeRequest(job) {
    const r = job.request || {};
    if (job.kind === "scenario") return typeof r.scenario === "string" ? r.scenario : `${(r.scenario || {}).name || "inline"} (document)`;
    if (job.kind === "operability") {
      const o = r.options || {};
      const over = r.site ? `built-in site ${r.site}` : `hindcast ${String(r.hindcast).slice(0, 12)}…`;
      return `operability over ${over}${o.failures ? "; intact and each group lost" : "; intact"}${o.window_hours ? `; ${o.window_hours} h windows` : ""}`;
    }
    if (job.kind === "study") {
      const list = (v) => (Array.isArray(v) ? v.join(", ") : `${v.from}:${v.to}:${v.step}`);
      const axes = (r.axes || []).map((a) => `${a.path} = ${list(a.values)}`).join("; ");
      return `design study (${r.objective || "level1"}, ${r.design || "full"}): ${axes}${r.target ? `; target ${r.target}` : ""}`;
    }
    if (job.kind === "level3") {
      const o = r.options || {};
      const dirs = o.directions_deg ? o.directions_deg.length : 36;
      return `DNV-ST-0111 Level 3: ${dirs} directions, ${o.seeds || 3} seeds, ${o.duration_s ? `${o.duration_s} s` : "3 h"} runs${o.failures ? "; intact and each group lost" : "; intact"}`;
    }
    const list = (v) => (Array.isArray(v) ? v.join(", ") : v ? `${v.from}:${v.to}:${v.step}` : "–");
    const speeds = r.adaptive ? `adaptive ±${r.adaptive} kn` : `${list(r.speeds_kn)} kn`;
    return `${speeds}; from ${list(r.directions_deg)}°; ${r.duration_s} s${r.seeds > 1 ? `; ${r.seeds} seeds` : ""}`;
  }

  // ---------------------------------------------------------------- jobs

  function jobRow(job, onCancel) {
    const cancel = TERMINAL.includes(job.status) ? null : h("button", {
      class: "danger", type: "button", "aria-label": `Cancel job ${job.id}`, onclick: () => onCancel(job.id),
    }, "Cancel");
    return h("tr", { id: `job-${job.id}`, "data-status": job.status },
      h("td", { class: "num" }, h("a", { href: `#/jobs/${job.id}` }, String(job.id))),
      h("td", {}, job.kind),
      h("td", {}, h("a", { href: `#/vessels/${encodeURIComponent(job.vessel)}?revision=${job.revision}` }, job.vessel), ` rev ${job.revision}`),
      h("td", {}, describeRequest(job), job.rerun_of ? [" (rerun of ", jobLink(job.rerun_of), ")"] : null),
      h("td", {}, statusCell(job)),
      h("td", {}, progressCell(job)),
      h("td", {}, when(job.created_at)),
      h("td", {}, cancel));
  }

  // "4:12:4" is a range, "4, 8, 12" a list; null when it is neither.
  function parseValues(text) {
    const s = text.trim();
    const range = s.match(/^(-?[\d.]+)\s*:\s*(-?[\d.]+)\s*:\s*([\d.]+)$/);
    if (range) return { from: +range[1], to: +range[2], step: +range[3] };
    const list = s.split(/[\s,]+/).filter(Boolean).map(Number);
    return list.length && list.every(Number.isFinite) ? list : null;
  }

  function field(id, label, input, hint) {
    input.id = id;
    if (hint) input.setAttribute("aria-describedby", `${id}-hint`);
    return h("div", { class: "field" }, h("label", { for: id }, label), input,
      hint ? h("span", { class: "hint", id: `${id}-hint` }, hint) : null);
  }

  function submitForm(vessels, scenarios, onSubmitted) {
    // a vessel with Level 1 data only cannot run a sweep or a scenario: listed, not selectable
    const vesselOptions = (blank) => [blank ? h("option", { value: "" }, blank) : null,
      vessels.filter((v) => v.simulatable !== false)
        .map((v) => h("option", { value: v.name }, `${v.name} (rev ${v.revision})`)),
      vessels.filter((v) => v.simulatable === false)
        .map((v) => h("option", { value: v.name, disabled: true }, `${v.name} (Level 1 only)`))];
    const kind = (value, text, checked) => h("label", {},
      h("input", { type: "radio", name: "kind", value, checked }), ` ${text}`);
    const sweep = h("fieldset", { id: "sweep-fields" }, h("legend", {}, "Sweep"), h("div", { class: "fields" },
      field("f-vessel", "Vessel", h("select", {}, vesselOptions())),
      field("f-speeds", "Wind speeds (kn)", h("input", { value: "4:12:4", required: true }), "from:to:step, or a list 4, 8, 12"),
      field("f-directions", "Wind directions (deg, from)", h("input", { value: "0:180:45", required: true }), "0 = ahead, 90 = starboard; 0:180 is mirrored for a symmetric vessel"),
      field("f-duration", "Duration of each run (s)", h("input", { type: "number", value: "60", min: "1", step: "any", required: true })),
      field("f-adaptive", "Adaptive resolution (kn)", h("input", { type: "number", min: "0", step: "any", placeholder: "grid" }), "empty: the grid above; a value: a search per direction (speeds not used)"),
      field("f-seeds", "Gust seeds per case", h("input", { type: "number", value: "1", min: "1", step: "1" }), "the worst seed counts")));
    const scenario = h("fieldset", { id: "scenario-fields", hidden: true, disabled: true }, h("legend", {}, "Scenario"),
      h("div", { class: "fields" },
        field("f-scenario", "Built-in scenario", h("select", {}, scenarios.map((s) => h("option", { value: s.name }, s.name))),
          "as `dpcap scenarios` lists them"),
        field("f-scenario-vessel", "Vessel", h("select", {}, vesselOptions("the scenario's own")))));
    const level3 = h("fieldset", { id: "level3-fields", hidden: true, disabled: true }, h("legend", {}, "DNV-ST-0111 Level 3"),
      h("div", { class: "fields" },
        field("f-l3-vessel", "Vessel", h("select", {}, vesselOptions())),
        field("f-l3-directions", "Environment directions (deg, from)", h("input", { value: "0:350:10", required: true }), "wind, current and waves collinear"),
        field("f-l3-seeds", "Realisations per wind", h("input", { type: "number", value: "3", min: "1", step: "1" }), "the standard asks for at least 3; the worst counts"),
        field("f-l3-duration", "Duration of each run (s)", h("input", { type: "number", min: "1", step: "any", placeholder: "3 h (Froude-scaled)" })),
        field("f-l3-failures", "Failure transients", h("input", { type: "checkbox" }), "also lose each redundancy group during the run")));
    const result = h("div", { id: "submit-result", "aria-live": "polite" });
    const form = h("form", { class: "panel", id: "submit-form", "aria-labelledby": "submit-heading" },
      h("h2", { id: "submit-heading" }, "Submit a job"),
      h("fieldset", {}, h("legend", {}, "What to run"), kind("sweep", "a sweep (DP capability polar)", true), " ",
        kind("scenario", "a built-in scenario (one run)"), " ", kind("level3", "a DNV-ST-0111 Level 3 study")),
      sweep, scenario, level3,
      h("div", { class: "actions" }, h("button", { type: "submit", id: "submit-job" }, "Submit job"), result));
    form.addEventListener("change", (e) => {
      if (e.target.name !== "kind") return;
      for (const [set, value] of [[sweep, "sweep"], [scenario, "scenario"], [level3, "level3"]]) {
        set.hidden = set.disabled = e.target.value !== value;
      }
    });
    form.addEventListener("submit", async (e) => {
      e.preventDefault();
      const request = jobRequest(form);
      if (request.error) {
        result.replaceChildren(h("div", { class: "problem", role: "alert" }, request.error));
        return;
      }
      try {
        const accepted = await api("jobs", "POST", request);
        result.replaceChildren(h("span", { class: "ok" }, "Submitted: ", jobLink(accepted.id), ` (${accepted.total} case${accepted.total === 1 ? "" : "s"}, ${accepted.reused} reused)`));
        onSubmitted(accepted.id);
      } catch (err) {
        result.replaceChildren(problemBox(err));
      }
    });
    return form;
  }

  // The job document the form describes, or {error}.
  function jobRequest(form) {
    const v = (id) => form.querySelector(`#${id}`).value.trim();
    const chosen = form.querySelector("input[name=kind]:checked").value;
    if (chosen === "level3") {
      const directions = parseValues(v("f-l3-directions"));
      if (!directions) return { error: "Environment directions: write from:to:step (0:350:10) or a list (0, 90, 180)." };
      const options = { directions_deg: expand(directions), seeds: +v("f-l3-seeds") || 3,
        failures: form.querySelector("#f-l3-failures").checked };
      if (v("f-l3-duration")) options.duration_s = +v("f-l3-duration");
      return { kind: "level3", vessel: v("f-l3-vessel"), options };
    }
    if (chosen === "scenario") {
      const r = { kind: "scenario", scenario: v("f-scenario") };
      if (v("f-scenario-vessel")) r.vessel = v("f-scenario-vessel");
      return r;
    }
    const r = { kind: "sweep", vessel: v("f-vessel"), duration_s: +v("f-duration") };
    r.directions_deg = parseValues(v("f-directions"));
    if (!r.directions_deg) return { error: "Wind directions: write from:to:step (0:180:45) or a list (0, 90, 180)." };
    if (v("f-adaptive")) r.adaptive = +v("f-adaptive");
    else {
      r.speeds_kn = parseValues(v("f-speeds"));
      if (!r.speeds_kn) return { error: "Wind speeds: write from:to:step (4:12:4) or a list (4, 8, 12)." };
    }
    if (v("f-seeds") && +v("f-seeds") !== 1) r.seeds = +v("f-seeds");
    return r;
  }

  async function jobsPage(view) {
    document.title = "Jobs – dpcap";
    const [jobs, vessels, scenarios] = await Promise.all([api("jobs"), api("vessels"), api("/dashboard/scenarios")]);
    const body = h("tbody", { id: "jobs-body" });
    const cancel = async (id) => {
      try {
        update(await api(`jobs/${id}`, "DELETE"));
      } catch (e) {
        flash(problemBox(e), true);
      }
    };
    const update = (job) => {
      const row = jobRow(job, cancel);
      const old = document.getElementById(`job-${job.id}`);
      if (old) old.replaceWith(row);
      else body.prepend(row);
      const none = document.getElementById("no-jobs");
      if (none) none.remove();
    };
    const follower = new Follower(update);
    const submitted = async (id) => {
      update(await api(`jobs/${id}`));
      follower.follow(id);
    };
    add(view, h("h1", {}, "Jobs"), submitForm(vessels, scenarios, submitted),
      h("h2", {}, "All jobs"),
      jobs.length ? null : h("p", { class: "muted", id: "no-jobs" }, "No jobs yet: submit one above."),
      h("table", { id: "jobs-table" }, h("caption", {}, "Newest first; progress is live (server-sent events)."),
        h("thead", {}, h("tr", {}, ["id", "kind", "vessel", "what", "status", "progress", "created", ""].map((c) => h("th", { scope: "col" }, c)))),
        body));
    for (const job of jobs) body.append(jobRow(job, cancel));
    for (const job of jobs) if (!TERMINAL.includes(job.status)) follower.follow(job.id);
  }

  // ---------------------------------------------------------------- one job

  async function jobPage(view, id) {
    const job = await api(`jobs/${id}`);
    if (job.kind === "scenario") return scenarioPage(view, job);
    if (job.kind === "level3") return level3Page(view, job);
    if (job.kind === "operability") return operabilityPage(view, job);
    if (job.kind === "study") return studyPage(view, job);
    return sweepPage(view, job);
  }

  // The job's header: facts that the event stream keeps current, and its actions.
  function jobHeader(job, title) {
    const live = h("div", { id: "job-facts" });
    const render = (j) => live.replaceChildren(facts([
      ["status", statusCell(j)],
      ["progress", progressCell(j)],
      ["vessel", h("a", { href: `#/vessels/${encodeURIComponent(j.vessel)}?revision=${j.revision}` }, j.vessel), ` revision ${j.revision}`],
      ["request", describeRequest(j)],
      j.rerun_of ? ["rerun of", jobLink(j.rerun_of)] : null,
      ["created", when(j.created_at)], ["started", when(j.started_at)], ["finished", when(j.finished_at)],
      j.error ? ["error", j.error] : null,
    ]));
    render(job);
    const actions = h("div", { class: "actions" });
    const renderActions = (j) => actions.replaceChildren(...[
      TERMINAL.includes(j.status) ? null : h("button", { class: "danger", type: "button", id: "cancel-job", onclick: async () => {
        try { render(await api(`jobs/${j.id}`, "DELETE")); } catch (e) { flash(problemBox(e), true); }
      } }, "Cancel job"),
      j.kind !== "scenario" ? h("button", { class: "secondary", type: "button", id: "rerun-job", onclick: async () => {
        try {
          const a = await api(`jobs/${j.id}/rerun`, "POST", {});
          navigate(`#/jobs/${a.id}`, h("span", {}, `Rerun of job ${j.id} started: ${a.reused} of ${a.total} cases reused.`));
        } catch (e) { flash(problemBox(e), true); }
      } }, "Rerun on the newest vessel revision") : null].filter(Boolean));
    renderActions(job);
    return { element: h("div", {}, h("h1", {}, title), live, actions), update: (j) => { render(j); renderActions(j); } };
  }

  // Calls `refresh` on every change of a running job, at most once a second, and once at its end.
  function followJob(job, header, refresh) {
    if (TERMINAL.includes(job.status)) return;
    let last = 0, timer = null;
    const follower = new Follower((doc) => {
      header.update(doc);
      clearTimeout(timer);
      const ended = TERMINAL.includes(doc.status);
      const wait = ended ? 0 : Math.max(0, 1000 - (Date.now() - last));
      timer = setTimeout(() => { last = Date.now(); refresh(doc); }, wait);
    });
    onLeave(() => clearTimeout(timer));
    follower.follow(job.id);
  }

  const vesselOf = (job) => api(`vessels/${encodeURIComponent(job.vessel)}?revision=${job.revision}`);

  async function sweepPage(view, job) {
    document.title = `Sweep ${job.id} – dpcap`;
    const stored = await vesselOf(job);
    const vessel = stored.vessel;
    const header = jobHeader(job, `Sweep ${job.id}: ${job.vessel}, revision ${job.revision}`);
    const polarDiv = h("div", { id: "polar", class: "plot square", role: "img", "aria-label": "polar of the static and dynamic limits" });
    const note = h("p", { id: "polar-note", class: "note" });
    const compare = h("div", { id: "compare" });
    const grid = h("div", { id: "grid" });
    const downloads = h("ul", { id: "downloads" });
    add(view, header.element,
      h("h2", {}, "DP capability polar"), note, polarDiv, compare,
      h("h2", {}, "Cases: wind speed × direction"), grid,
      h("h2", {}, "Downloads"), downloads);
    const state = { other: null, otherLabel: null };
    // a large sweep's cases come a page at a time (its grid would not fit a screen anyway)
    const paged = job.progress.total > GRID_MAX_CASES;
    if (paged) grid.replaceChildren(casePages(job, vessel));
    const draw = async () => {
      const [polar, cases] = await Promise.all([api(`jobs/${job.id}/polar`),
        paged ? Promise.resolve(null) : api(`jobs/${job.id}/cases`)]);
      const mirror = DpPlots.coversHalf(polar.directions_deg) && DpPlots.isSymmetric(vessel);
      note.textContent = polarNote(polar, vessel, mirror);
      const other = state.other ? await comparison(job.id, state.other, state.otherLabel, compare) : null;
      plot(polarDiv, DpPlots.polarFigure(polar, mirror, other));
      if (!paged) grid.replaceChildren(caseGrid(job, polar, cases, vessel));
      if (polar.adaptive && !paged) grid.append(adaptiveTable(polar));
    };
    await draw();
    compare.before(await compareControl(job, (otherId, label) => {
      state.other = otherId;
      state.otherLabel = label;
      if (!otherId) compare.replaceChildren();
      draw().catch((e) => compare.replaceChildren(problemBox(e)));
    }));
    downloads.append(...downloadLinks(job.id));
    followJob(job, header, () => draw().catch((e) => flash(problemBox(e), true)));
  }

  function polarNote(polar, vessel, mirror) {
    const parts = [];
    if (mirror) parts.push("Computed from 0 to 180 deg; the vessel is port-starboard symmetric, so 180 to 360 deg is that half mirrored.");
    else if (DpPlots.coversHalf(polar.directions_deg)) parts.push("Computed from 0 to 180 deg only; the vessel is not port-starboard symmetric, so the other half is not shown.");
    parts.push("Wind from the direction shown (0 = ahead, 90 = starboard); static limit: thrust balances the mean wind; dynamic: every case up to that speed kept position within the criteria.");
    if (!polar.complete) parts.push("The sweep has not finished: the dynamic limits follow when every case is in.");
    if (polar.level1) parts.push(`DNV-ST-0111 Level 1 on these directions: ${polar.level1.notation}; its limiting wind (dashed) adds the standard's current and waves, the dynamic factor 1.25 and the thrust losses.`);
    return parts.join(" ");
  }

  const expand = (v) => {
    if (Array.isArray(v)) return v;
    if (!v) return [];
    const out = [];
    for (let i = 0; v.from + i * v.step <= v.to + 1e-9; i++) out.push(v.from + i * v.step);
    return out;
  };

  // Other sweeps over the same directions (the compare endpoint needs that), reruns first.
  async function compareControl(job, onChange) {
    const jobs = await api("jobs");
    const directions = JSON.stringify(expand(job.request.directions_deg));
    const comparable = jobs.filter((j) => j.id !== job.id && j.kind === "sweep" && j.status !== "cancelled" &&
      JSON.stringify(expand(j.request.directions_deg)) === directions);
    const related = (j) => j.rerun_of === job.id || j.id === job.rerun_of;
    comparable.sort((a, b) => related(b) - related(a) || b.id - a.id);
    const select = h("select", { id: "compare-with" }, h("option", { value: "" }, "none"),
      comparable.map((j) => h("option", { value: String(j.id) },
        `job ${j.id}: ${j.vessel} rev ${j.revision}${j.rerun_of === job.id ? " (a rerun of this one)" : j.id === job.rerun_of ? " (this one reruns it)" : ""}`)));
    select.addEventListener("change", () => onChange(select.value ? +select.value : null, select.value ? `job ${select.value}` : null));
    return h("div", { class: "panel" }, field("compare-with", "Overlay another sweep (dotted)", select,
      comparable.length ? "the difference table below is that job minus this one" : "no other sweep over the same directions yet"));
  }

  // Fetches the comparison, shows its difference table, returns the other job's limits.
  async function comparison(id, otherId, label, box) {
    const c = await api(`jobs/${id}/compare/${otherId}`);
    const rows = c.directions_deg.map((d, i) => h("tr", {},
      h("td", { class: "num" }, fmt(d, 0)),
      h("td", { class: "num" }, fmt(c.a.static_limit_kn[i])), h("td", { class: "num" }, fmt(c.b.static_limit_kn[i])),
      h("td", { class: "num" }, fmt(c.static_difference_kn[i])),
      h("td", { class: "num" }, fmt(c.a.dynamic_limit_kn[i])), h("td", { class: "num" }, fmt(c.b.dynamic_limit_kn[i])),
      h("td", { class: "num" }, fmt(c.dynamic_difference_kn[i]))));
    box.replaceChildren(table(`Job ${c.b.job} (revision ${c.b.revision}) against job ${c.a.job} (revision ${c.a.revision}), kn`,
      ["from (deg)", `static ${c.a.job}`, `static ${c.b.job}`, "static diff", `dynamic ${c.a.job}`, `dynamic ${c.b.job}`, "dynamic diff"],
      rows, { id: "compare-table" }),
    h("p", {}, h("a", { href: `${API}/jobs/${id}/compare/${otherId}?format=csv`, download: `compare-${id}-${otherId}.csv` }, "comparison as CSV")));
    return { label, static_limit_kn: c.b.static_limit_kn, dynamic_limit_kn: c.b.dynamic_limit_kn };
  }

  function downloadLinks(id) {
    const link = (path, name, text) => h("li", {}, h("a", { href: `${API}/jobs/${id}/${path}`, download: name }, text));
    return [
      link("polar", `polar-${id}.json`, "polar (JSON)"),
      link("polar?format=csv", `polar-${id}.csv`, "polar (CSV)"),
      link("cases", `cases-${id}.json`, "every case's result (JSON)"),
      link("cases?format=ndjson", `cases-${id}.ndjson`, "every case's result (NDJSON, streamed)"),
      link("cases?format=parquet", `cases-${id}.parquet`, "every case's result (Parquet)"),
    ];
  }

  // Sweeps with more cases than this list them by pages instead of drawing the grid.
  const GRID_MAX_CASES = 2000;
  const PAGE = 100;

  // A large sweep's finished cases, PAGE at a time (`/cases?limit&cursor`).
  function casePages(job, vessel) {
    const box = h("div", { id: "case-pages" });
    const cursors = [];
    const show = async (cursor) => {
      const query = `limit=${PAGE}` + (cursor === null ? "" : `&cursor=${cursor}`);
      const cases = await api(`jobs/${job.id}/cases?${query}`);
      const rows = cases.map((c) => h("tr", { "data-case": String(c.case) },
        h("td", { class: "num" }, c.has_timeseries ? h("a", { href: `#/jobs/${job.id}/cases/${c.case}` }, String(c.case)) : String(c.case)),
        h("td", { class: "num" }, fmt(c.speed_kn, 2)), h("td", { class: "num" }, fmt(c.direction_deg, 1)),
        h("td", { class: "num" }, String(c.seed)),
        h("td", {}, h("span", { class: c.passed ? "status-done" : "status-failed" }, c.passed ? "passed" : "failed")),
        h("td", { class: "num" }, fmt(c.max_position_error_m / vessel.hull.loa)),
        h("td", { class: "num" }, fmt(c.max_heading_error_deg, 1))));
      const last = cases.length ? cases[cases.length - 1].case : null;
      const back = h("button", { type: "button", id: "cases-previous", disabled: cursors.length === 0 }, "← previous");
      const next = h("button", { type: "button", id: "cases-next", disabled: cases.length < PAGE }, "next →");
      back.addEventListener("click", () => show(cursors.pop() ?? null).catch((e) => box.replaceChildren(problemBox(e))));
      next.addEventListener("click", () => { cursors.push(cursor); show(last).catch((e) => box.replaceChildren(problemBox(e))); });
      box.replaceChildren(
        h("p", {}, `${job.progress.total} cases: too many for a grid, listed ${PAGE} at a time in case order `,
          "(finished ones only; all of them: the NDJSON or Parquet download)."),
        table(null, ["case", "speed (kn)", "from (deg)", "seed", "result", "largest position error (Loa)", "largest heading error (deg)"],
          rows, { id: "cases-table" }),
        h("p", {}, back, " ", next));
    };
    show(null).catch((e) => box.replaceChildren(problemBox(e)));
    return box;
  }

  // One finished case of a job without loading all of them (a page of one after the case
  // before it), or undefined.
  async function findCase(id, caseId) {
    const query = caseId > 0 ? `limit=1&cursor=${caseId - 1}` : "limit=1";
    const found = await api(`jobs/${id}/cases?${query}`);
    return found.find((x) => x.case === caseId);
  }

  // The grid of cases: a row per wind speed, a column per direction; several seeds share a cell
  // (passed only if every seed passed; the largest error shown, linked to that seed's run).
  function caseGrid(job, polar, cases, vessel) {
    if (!cases.length) return h("p", { class: "muted" }, "No case has finished yet.");
    const limit = ((job.request.criteria || {}).max_position_error_loa ?? 0.7) * vessel.hull.loa;
    const speeds = [...new Set(cases.map((c) => c.speed_kn))].sort((a, b) => a - b);
    const cell = (speed, direction) => {
      const here = cases.filter((c) => c.speed_kn === speed && c.direction_deg === direction);
      if (!here.length) return h("td", { class: "empty" }, h("span", { class: "muted", title: "not run" }, "·"));
      const worst = here.reduce((a, b) => (b.max_position_error_m > a.max_position_error_m ? b : a));
      const passed = here.every((c) => c.passed);
      const ratio = Math.min(1, worst.max_position_error_m / limit);
      const style = passed ? `background: hsl(135, 50%, ${88 - 38 * ratio}%)` : "background: hsl(4, 72%, 44%)";
      const label = `${fmt(speed, 1)} kn from ${fmt(direction, 0)}°: ${passed ? "passed" : "failed"}, ` +
        `largest position error ${fmt(worst.max_position_error_m, 3)} m (${fmt(worst.max_position_error_m / vessel.hull.loa)} Loa), ` +
        `heading error ${fmt(Math.max(...here.map((c) => c.max_heading_error_deg)), 1)} deg` +
        (here.length > 1 ? ` over ${here.length} seeds` : "");
      const text = `${passed ? "✓" : "✗"} ${fmt(worst.max_position_error_m / vessel.hull.loa)}`;
      const content = worst.has_timeseries
        ? h("a", { href: `#/jobs/${job.id}/cases/${worst.case}`, "aria-label": label, title: label }, text)
        : h("span", { title: label, "aria-label": label }, text);
      return h("td", { class: passed ? "pass" : "fail", style, "data-case": String(worst.case) }, content);
    };
    const head = ["speed (kn) \\ from (deg)", ...polar.directions_deg.map((d) => `${fmt(d, 0)}°`)];
    const rows = speeds.map((s) => h("tr", {}, h("th", { scope: "row", class: "num" }, fmt(s, 1)),
      polar.directions_deg.map((d) => cell(s, d))));
    return h("div", {},
      h("p", {}, "Each cell: ✓ passed / ✗ failed and the largest position error in Loa; the green darkens towards the ",
        `limit of ${fmt(limit, 3)} m (${fmt(limit / vessel.hull.loa)} Loa); red: failed (on position or on heading, `,
        `limit ${(job.request.criteria || {}).max_heading_error_deg ?? 15} deg). Hover a cell for both errors; links open the case's time series.`),
      table(null, head, rows, { class: "grid", id: "case-grid" }));
  }

  // An adaptive sweep's searches: per direction the limit found and the speed that failed.
  function adaptiveTable(polar) {
    const rows = polar.adaptive.slice().sort((a, b) => a.direction_deg - b.direction_deg).map((a) => h("tr", {},
      h("td", { class: "num" }, fmt(a.direction_deg, 0)), h("td", { class: "num" }, fmt(a.limit_kn)),
      h("td", { class: "num" }, fmt(a.failing_kn)), h("td", { class: "num" }, String(a.cases)),
      h("td", { class: "num" }, fmt(a.position_error_spread_m, 3))));
    return table("Adaptive search per direction (its runs keep no time series)",
      ["from (deg)", "limit (kn)", "lowest failing (kn)", "runs", "position error spread over seeds (m)"], rows, { id: "adaptive-table" });
  }

  // ---------------------------------------------------------------- a DNV-ST-0111 Level 3 study

  // Per direction the intact and worst-case limits of the searches done so far (null elsewhere).
  function level3Limits(doc) {
    const dirs = doc.report ? doc.report.directions_deg : ((doc.request || {}).directions_deg || []);
    const at = (d) => dirs.indexOf(d);
    const blank = () => dirs.map(() => null);
    const intact = { dp: blank(), wind: blank() };
    const worst = { dp: blank(), wind: blank(), group: blank() };
    let anyFailure = false;
    for (const s of doc.searches) {
      const k = at(s.direction_deg);
      if (k < 0) continue;
      if (s.condition === "intact") {
        intact.dp[k] = s.dp_number;
        intact.wind[k] = s.limit_wind_mps;
        continue;
      }
      anyFailure = true;
      if (worst.wind[k] === null || s.limit_wind_mps < worst.wind[k]) {
        worst.dp[k] = s.dp_number;
        worst.wind[k] = s.limit_wind_mps;
        worst.group[k] = s.condition;
      }
    }
    return { directions_deg: dirs, intact, worst: anyFailure ? worst : null };
  }

  function searchesTable(id, doc) {
    const rows = doc.searches.map((s) => {
      const st = s.statistics;
      const tr = s.transient;
      return h("tr", {},
        h("td", {}, s.condition),
        h("td", { class: "num" }, fmt(s.direction_deg, 0)),
        h("td", { class: "num" }, String(s.dp_number)),
        h("td", { class: "num" }, fmt(s.limit_wind_mps, 2)),
        h("td", { class: "num" }, st ? `${fmt(st.position_m.mean)} ± ${fmt(st.position_m.std)} (max ${fmt(st.position_m.max)})` : "–"),
        h("td", { class: "num" }, st ? `${fmt(st.heading_deg.min, 1)} to ${fmt(st.heading_deg.max, 1)}` : "–"),
        h("td", { class: "num" }, tr ? (tr.recovery_time_s === null ? "not recovered" : `${fmt(tr.recovery_time_s, 0)} s`) : "–"),
        h("td", { class: "num" }, String(s.runs)),
        h("td", {}, s.has_timeseries ? h("a", { href: `#/jobs/${id}/cases/${s.case}` }, "footprint") : "–"));
    });
    return table("Each search: the limit, the worst realisation's deviations there (mean ± std, max) and, after a failure, the time to recover",
      ["condition", "from (deg)", "DP number", "limiting wind (m/s)", "position (m)", "heading (deg)", "recovery", "runs", ""],
      rows, { id: "searches-table" });
  }

  async function level3Page(view, job) {
    document.title = `Level 3 study ${job.id} – dpcap`;
    const header = jobHeader(job, `DNV-ST-0111 Level 3 study ${job.id}: ${job.vessel}, revision ${job.revision}`);
    const note = h("p", { id: "level3-note", class: "notation" });
    const numbers = h("div", { id: "plot-level3-numbers", class: "plot compass", role: "img", "aria-label": "DP number polar, Level 3 beside Level 1" });
    const wind = h("div", { id: "plot-level3-wind", class: "plot compass", role: "img", "aria-label": "limiting wind speed polar, Level 3 beside Level 1" });
    const searches = h("div", { id: "searches" });
    const base = `${API}/jobs/${job.id}/level3`;
    const downloads = h("p", { id: "level3-downloads" });
    add(view, header.element, note, h("div", { class: "row" }, numbers, wind), downloads,
      h("h2", {}, "Searches per direction and condition"), searches);
    const draw = async () => {
      const doc = await api(`jobs/${job.id}/level3`);
      doc.request = job.request.options || {};
      if (!doc.request.directions_deg) doc.request.directions_deg = Array.from({ length: 36 }, (_, i) => 10 * i);
      const limits = level3Limits(doc);
      const l3 = doc.report ? doc.report.notation : `Level 3: ${doc.done} of ${doc.total} searches done`;
      note.replaceChildren(h("strong", { id: "level3-notation" }, l3),
        ...(doc.level1 ? [" beside ", h("strong", { id: "level1-notation" }, doc.level1.notation),
          " (Level 1 on the same directions, dashed)"] : [" (the vessel has no Level 1 data)"]));
      const figures = DpPlots.level3Figures(limits, doc.level1 ? { dp_number: doc.level1.dp_number, limit_wind_mps: doc.level1.limit_wind_mps } : null, l3);
      plot(numbers, figures.numbers);
      plot(wind, figures.wind);
      downloads.replaceChildren(...(doc.complete ? ["Report: ", h("a", { href: base, download: `level3-${job.id}.json` }, "JSON"), " · ",
        h("a", { href: `${base}?format=csv`, download: `level3-${job.id}.csv` }, "CSV")] : []));
      searches.replaceChildren(doc.searches.length ? searchesTable(job.id, doc) : h("p", { class: "muted" }, "No search has finished yet."));
    };
    await draw();
    followJob(job, header, () => draw().catch((e) => flash(problemBox(e), true)));
  }

  // An operability question: the rose of workable shares per heading, the month x heading heat
  // map, the best heading's shares and its weather-window curve, once every chunk is in.
  async function operabilityPage(view, job) {
    document.title = `Operability ${job.id} – dpcap`;
    const header = jobHeader(job, `Operability ${job.id}: ${job.vessel}, revision ${job.revision}`);
    const note = h("div", { id: "operability-note" });
    const rose = h("div", { id: "plot-operability-rose", class: "plot compass", role: "img", "aria-label": "workable share per heading" });
    const months = h("div", { id: "plot-operability-months", class: "plot", role: "img", "aria-label": "workable share by month and heading" });
    const windows = h("div", { id: "plot-operability-windows", class: "plot", role: "img", "aria-label": "weather-window curve: start share by window length" });
    const base = `${API}/jobs/${job.id}/operability`;
    add(view, header.element, note, h("div", { class: "row" }, rose, months), windows);
    const draw = async () => {
      let doc;
      try {
        doc = await api(`jobs/${job.id}/operability`);
      } catch (e) {
        if (e.status !== 409) throw e;
        note.replaceChildren(h("p", { class: "muted" }, (e.problem && e.problem.detail) || "not answered yet"));
        return;
      }
      const pct = (x) => `${fmt(100 * x, 1)} %`;
      const best = doc.best_heading;
      note.replaceChildren(
        h("p", { id: "operability-best" }, doc.probability_total === undefined ? "At the best heading each hour: " : "At the best heading of each sea state: ", h("strong", {}, pct(best.intact.workable_share)), " intact",
          best.worst_case ? [", ", h("strong", {}, pct(best.worst_case.workable_share)), " after the worst single failure"] : "",
          doc.probability_total === undefined
            ? ` of ${doc.hours} h (${doc.skipped_hours} skipped), ${doc.first_time} to ${doc.last_time}.`
            : ` of the sea states' probability (${doc.cells} cells, ${doc.source || "a scatter diagram"}; headings relative to the weather).`),
        h("p", { class: "muted", id: "operability-credit" }, doc.conventions, doc.credit ? `. Weather data: ${doc.credit}.` : "."),
        h("p", {}, "Answer: ", h("a", { href: base, download: `operability-${job.id}.json` }, "JSON"), " · ",
          h("a", { href: `${base}?format=csv`, download: `operability-${job.id}.csv` }, "CSV")));
      const figures = DpPlots.operabilityFigures(doc);
      plot(rose, figures.rose);
      if (figures.months) {
        plot(months, figures.months);
      } else {
        months.classList.remove("plot");
        months.replaceChildren(h("p", { class: "muted" }, "No month map: the scatter diagram has no months."));
      }
      // a built-in site's answer is over a scatter diagram: no persistence, so no windows
      if (best.intact.window_curve) {
        plot(windows, DpPlots.windowCurveFigure(doc));
      } else {
        windows.classList.remove("plot");
        windows.replaceChildren(h("p", { class: "muted" }, "No weather windows: the answer is over a scatter diagram, which has no persistence."));
      }
    };
    await draw();
    followJob(job, header, () => draw().catch((e) => flash(problemBox(e), true)));
  }

  // A design study: its charts (the objective against one axis, a heat map over two, the Pareto
  // front, a tornado), the target searches' answers and one row per variant opening its page.
  async function studyPage(view, job) {
    document.title = `Study ${job.id} – dpcap`;
    const header = jobHeader(job, `Design study ${job.id}: ${job.vessel}, revision ${job.revision}`);
    const note = h("div", { id: "study-note" });
    const box = (id, label) => h("div", { id, class: "plot", role: "img", "aria-label": label });
    const plots = { axis: box("plot-study-axis", "DP numbers against the axis"), heatmap: box("plot-study-heatmap", "capability over two axes"),
      pareto: box("plot-study-pareto", "installed power against capability"), tornado: box("plot-study-tornado", "sensitivity to each axis") };
    const variants = h("div", { id: "study-variants" });
    const base = `${API}/jobs/${job.id}/study`;
    add(view, header.element, note, ...Object.values(plots), variants);
    const draw = async () => {
      let doc;
      try {
        doc = await api(`jobs/${job.id}/study`);
      } catch (e) {
        if (e.status !== 409) throw e;
        note.replaceChildren(h("p", { class: "muted" }, (e.problem && e.problem.detail) || "not finished yet"));
        return;
      }
      const failed = doc.variants.filter((v) => v.status !== "ok").length;
      const found = [];
      if (doc.least) {
        const refined = doc.least.refinement;
        const digits = refined ? 2 : 0;
        const method = refined ? { bisection: "bisection", grid: "grid refinement" }[refined.method] : "";
        found.push(h("p", { id: "study-least" }, doc.least.value === null ? `No least value: ${doc.least.reason}.`
          : [`Least ${doc.axes[0].path} meeting the target: `, h("strong", {}, fmt(doc.least.value, digits)),
            doc.least.below === null ? "" : ` (${fmt(doc.least.below, digits)} does not)`,
            doc.least.failing_above.length ? `; above it ${doc.least.failing_above.join(", ")} fail again` : "",
            refined ? `; ${method} to ${refined.resolution} over ${refined.evaluated.length} further variants from the grid's ${refined.grid_value} (${refined.grid_below} does not)` : "", "."]));
      }
      if (doc.least_power) {
        const lp = doc.least_power;
        found.push(h("p", { id: "study-least-power" }, lp.variant === null ? "No variant meets the target."
          : ["Least installed power meeting the target: ", h("strong", {}, `${fmt(lp.installed_power_kw, 0)} kW`), " (",
            h("a", { href: `#/jobs/${job.id}/variants/${lp.variant}` }, `variant ${lp.variant}`), `; ${lp.meeting} of ${doc.variants.length} meet it).`]));
      }
      note.replaceChildren(
        h("p", {}, `${doc.variants.length} variants (${doc.design}), objective ${doc.objective}, edition ${doc.edition}; ${failed} failed.`),
        ...found,
        h("p", {}, "Report: ", h("a", { href: base, download: `study-${job.id}.json` }, "JSON"), " · ",
          h("a", { href: `${base}?format=csv`, download: `study-${job.id}.csv` }, "CSV"), " · ",
          h("a", { href: `${base}?format=parquet`, download: `study-${job.id}.parquet` }, "Parquet")));
      const figures = DpPlots.studyFigures(doc);
      for (const [name, div] of Object.entries(plots)) {
        if (figures[name]) plot(div, figures[name]);
        else div.remove();
      }
      const paths = doc.axes.map((a) => a.path).concat(doc.links.map((l) => l.path));
      const rows = doc.variants.map((v, k) => h("tr", {},
        h("td", {}, h("a", { href: `#/jobs/${job.id}/variants/${k}` }, String(k))),
        paths.map((p) => h("td", { class: "num" }, fmt(v.values[p], 1))),
        h("td", { class: "num" }, v.installed_power_kw === null ? "–" : fmt(v.installed_power_kw, 0)),
        h("td", {}, variantAnswer(v)),
        h("td", { class: "num" }, DpPlots.variantCapability(v) === null ? "–" : fmt(DpPlots.variantCapability(v), 2)),
        h("td", {}, doc.pareto.includes(k) ? "Pareto" : "")));
      const figure = doc.figure ? doc.figure.label : "worst case's mean limiting wind, m/s";
      variants.replaceChildren(table("Variants", ["variant", ...paths, "installed power (kW)", doc.objective || "level1", figure, ""],
        rows, { id: "study-table" }));
    };
    await draw();
    followJob(job, header, () => draw().catch((e) => flash(problemBox(e), true)));
  }

  // A variant's answer in a few words: its notation (Level 1 or 3), its share, else its status.
  function variantAnswer(v) {
    const levelled = v.level1 || v.level3;
    if (levelled) return levelled.notation;
    if (v.operability) return `${fmt(100 * (v.operability.worst_case || v.operability.intact).best_heading, 1)} % workable`;
    const site = v.level2_site;
    if (site) return `least ${fmt(Math.min(...(site.worst_case ? site.worst_case.limit_wind_mps : site.intact)), 2)} m/s`;
    return v.status;
  }

  // One variant of a study: its values and its Level 1, as the vessel page draws a vessel's.
  async function variantPage(view, id, k) {
    const job = await api(`jobs/${id}`);
    document.title = `Variant ${k} of study ${id} – dpcap`;
    const doc = await api(`jobs/${id}/study`);
    const v = doc.variants[+k];
    if (!v) throw new Error(`study ${id} has no variant ${k}`);
    add(view, h("h1", {}, `Variant ${k} of study `, jobLink(job.id), `: ${job.vessel}, revision ${job.revision}`),
      facts([...Object.entries(v.values).map(([p, x]) => [p, fmt(x, 2)]),
        ["installed power", v.installed_power_kw === null ? "–" : `${fmt(v.installed_power_kw, 0)} kW`],
        ["status", v.status]]));
    if (v.operability) {
      // the workable share per heading, intact and in the worst case, as the operability page's rose
      const shares = h("div", { id: "plot-variant-shares", class: "plot compass", role: "img", "aria-label": "workable share per heading" });
      const o = v.operability;
      const best = (o.worst_case || o.intact).best_heading;
      add(view, h("p", { class: "notation" }, h("strong", { id: "variant-share" }, `${fmt(100 * best, 1)} % workable at the best heading`)), shares);
      plot(shares, DpPlots.variantShares(doc.directions_deg, o));
      return;
    }
    // a variant's Level 1 (or Level 3: the same fields) keeps the notation, intact and worst
    // case: no failures per group
    const levelled = v.level1 || v.level3;
    if (!levelled) return;
    const report = Object.assign({ directions_deg: doc.directions_deg, failures: [] }, levelled);
    const figures = DpPlots.level1Figures(report);
    const numbers = h("div", { id: "plot-variant-numbers", class: "plot compass", role: "img", "aria-label": "DP number polar" });
    const wind = h("div", { id: "plot-variant-wind", class: "plot compass", role: "img", "aria-label": "limiting wind speed polar" });
    add(view, h("p", { class: "notation" }, h("strong", { id: "variant-notation" }, levelled.notation)), h("div", { class: "row" }, numbers, wind));
    plot(numbers, figures.numbers);
    plot(wind, figures.wind);
  }

  // One search of a Level 3 study: its runs, and the footprint of the worst realisation at the
  // limit with the failure instant marked.
  async function searchPage(view, job, caseId) {
    document.title = `Search ${caseId} of Level 3 study ${job.id} – dpcap`;
    const [stored, c] = await Promise.all([vesselOf(job), findCase(job.id, caseId)]);
    if (!c) throw new Error(`job ${job.id} has no finished search ${caseId}`);
    const vessel = stored.vessel;
    const scale = vessel.froude_scale || 1;
    const limitM = 5 / scale;
    const tr = c.transient;
    add(view, h("h1", {}, `Level 3 study ${job.id}: ${c.condition}, from ${fmt(c.direction_deg, 0)}°`),
      h("p", {}, h("a", { href: `#/jobs/${job.id}` }, `← study ${job.id}`)),
      facts([
        ["DP number", String(c.dp_number)],
        ["limiting wind", `${fmt(c.limit_wind_mps, 2)} m/s`],
        tr ? ["failure", `${tr.group} lost at ${fmt(tr.at_s, 0)} s (${tr.thrusters_lost.join(", ")})`] : null,
        tr ? ["after the failure", `largest deviation ${fmt(tr.max_position_error_m)} m, ${fmt(tr.max_heading_error_deg, 1)} deg; ${tr.recovery_time_s === null ? "not recovered" : `back within the criteria after ${fmt(tr.recovery_time_s, 0)} s`}`] : null,
        ["runs of the search", String(c.cases.length)],
        ["worker", c.reused ? "reused from an earlier job" : c.worker || "–"],
      ]),
      table("The search's runs", ["wind (m/s)", "seed", "held", "largest position (m)", "largest heading (deg)", "simulated (s)"],
        c.cases.map((r) => h("tr", {},
          h("td", { class: "num" }, fmt(r.case.wind_mps, 2)), h("td", { class: "num" }, String(r.case.seed)),
          h("td", {}, h("span", { class: r.passed ? "status-done" : "status-failed" }, r.passed ? "held" : "lost")),
          h("td", { class: "num" }, fmt(r.max_position_error_m)), h("td", { class: "num" }, fmt(r.max_heading_error_deg, 1)),
          h("td", { class: "num" }, fmt(r.simulated_s, 0)))), { id: "runs-table" }));
    if (!c.has_timeseries) {
      add(view, h("p", { class: "muted" }, "Nothing held in this direction: there is no footprint."));
      return;
    }
    const seriesBase = `${API}/jobs/${job.id}/cases/${caseId}/timeseries`;
    const series = await api(seriesBase);
    const list = DpPlots.footprintFigures(series, { vessel, limitM, headingLimitDeg: 3, failure: tr ? { group: tr.group, at_s: tr.at_s } : null });
    const divs = list.map(({ id }) => h("div", { id, class: "plot", role: "img", "aria-label": id.replace("plot-", "") + " plot" }));
    add(view, h("h2", {}, "Footprint of the worst realisation at the limit"), seriesLinks(seriesBase), divs);
    list.forEach(({ figure }, i) => plot(divs[i], figure));
  }

  // ---------------------------------------------------------------- runs: a case, a scenario

  function seriesLinks(base) {
    return h("p", {}, "Time series: ", h("a", { href: base, download: "timeseries.json" }, "JSON"), " · ",
      h("a", { href: `${base}?format=csv`, download: "timeseries.csv" }, "CSV"));
  }

  function figures(view, series, ctx) {
    const list = DpPlots.runFigures(series, ctx);
    const divs = list.map(({ id }) => h("div", { id, class: "plot", role: "img", "aria-label": id.replace("plot-", "") + " plot" }));
    add(view, h("h2", {}, "Figures"), h("p", { class: "muted" },
      "As the paper's Figures 4-14, interactive: drag to zoom, double-click to reset, click a legend entry to hide its line."),
      divs);
    list.forEach(({ figure }, i) => plot(divs[i], figure));
  }

  async function casePage(view, id, caseId) {
    document.title = `Case ${caseId} of sweep ${id} – dpcap`;
    const job = await api(`jobs/${id}`);
    if (job.kind === "level3") return searchPage(view, job, +caseId);
    const [stored, c] = await Promise.all([vesselOf(job), findCase(id, +caseId)]);
    if (!c) throw new Error(`job ${id} has no finished case ${caseId}`);
    const vessel = stored.vessel;
    const base = `${API}/jobs/${id}/cases/${caseId}/timeseries`;
    const series = await api(base);
    const limitLoa = (job.request.criteria || {}).max_position_error_loa ?? 0.7;
    add(view, h("h1", {}, `Case ${caseId} of sweep ${id}: ${fmt(c.speed_kn, 1)} kn from ${fmt(c.direction_deg, 0)}°, seed ${c.seed}`),
      h("p", {}, h("a", { href: `#/jobs/${id}` }, `← sweep ${id}`)),
      facts([
        ["result", h("span", { class: c.passed ? "status-done" : "status-failed" }, c.passed ? "passed" : "failed")],
        ["largest position error", `${fmt(c.max_position_error_m, 3)} m (${fmt(c.max_position_error_m / vessel.hull.loa)} Loa; limit ${limitLoa} Loa)`],
        ["largest heading error", `${fmt(c.max_heading_error_deg, 1)} deg`],
        ["failed at", c.failure_time_s == null ? "–" : `${fmt(c.failure_time_s, 1)} s`],
        ["simulated", `${fmt(c.simulated_s, 1)} s`],
        ["vessel", `${job.vessel} revision ${job.revision}`],
        ["worker", c.reused ? "reused from an earlier job" : c.worker || "–"],
      ]),
      seriesLinks(base));
    // a sweep case holds its start pose: the setpoint is the origin
    figures(view, series, {
      vessel,
      windMeanMps: c.speed_kn * DpPlots.KN,
      circle: { x: 0, y: 0, r: limitLoa * vessel.hull.loa, label: `${limitLoa} Loa` },
    });
  }

  async function scenarioOf(job) {
    const s = job.request.scenario;
    if (typeof s !== "string") return s;
    const builtins = await api("/dashboard/scenarios");
    const found = builtins.find((b) => b.name === s);
    return found ? found.scenario : null;
  }

  // Station keeping is judged around its (last) setpoint, else its start pose.
  function setpointCircle(scenario, loa) {
    if (!scenario || !scenario.mode || scenario.mode.kind !== "station_keeping") return null;
    const points = scenario.mode.setpoints || [];
    const last = points[points.length - 1];
    const pose = (scenario.initial && scenario.initial.pose) || [0, 0, 0];
    const [x, y] = last ? [last.x_m, last.y_m] : pose;
    const limitLoa = (scenario.criteria || {}).max_position_error_loa ?? 0.7;
    return { x, y, r: limitLoa * loa, label: `${limitLoa} Loa` };
  }

  async function scenarioPage(view, job) {
    document.title = `Scenario ${job.id} – dpcap`;
    const [stored, scenario] = await Promise.all([vesselOf(job), scenarioOf(job)]);
    const vessel = stored.vessel;
    const name = scenario ? scenario.name : describeRequest(job);
    const header = jobHeader(job, `Scenario ${job.id}: ${name} on ${job.vessel}, revision ${job.revision}`);
    const results = h("div", { id: "run" });
    add(view, header.element, scenario && scenario.description ? h("p", {}, scenario.description) : null, results);
    const show = async (doc) => {
      if (doc.status !== "done") {
        const ended = TERMINAL.includes(doc.status);
        results.replaceChildren(h("p", { class: "muted" }, ended
          ? `The run ended ${doc.status}: it has no time series.`
          : `The figures follow when the run is done (now ${doc.status}).`));
        return;
      }
      const full = await api(`jobs/${job.id}`);
      const base = `${API}/jobs/${job.id}/timeseries`;
      const series = await api(base);
      const sum = full.summary || {};
      const wind = scenario && scenario.environment && scenario.environment.wind;
      // only station keeping has criteria; the other modes measure from the start
      const keeping = !scenario || (scenario.mode && scenario.mode.kind === "station_keeping");
      results.replaceChildren(h("h2", {}, "Result"), facts([
        ["result", keeping ? h("span", { class: sum.passed ? "status-done" : "status-failed" }, sum.passed ? "passed" : "failed")
          : `no criteria (${scenario.mode.kind.replace("_", " ")})`],
        [keeping ? "largest position error" : "largest distance from the start",
          `${fmt(sum.max_position_error_m, 3)} m (${fmt(sum.max_position_error_m / vessel.hull.loa)} Loa)`],
        [keeping ? "largest heading error" : "largest heading change", `${fmt(sum.max_heading_error_deg, 1)} deg`],
        ["thrust utilisation", `mean ${fmt(100 * sum.mean_thrust_utilisation, 0)} %, largest ${fmt(100 * sum.max_thrust_utilisation, 0)} %`],
        ["simulated", `${fmt(sum.simulated_s, 1)} s`],
      ]), seriesLinks(base));
      figures(results, series, {
        vessel,
        windMeanMps: wind ? wind.speed_kn * DpPlots.KN : 0,
        circle: setpointCircle(scenario, vessel.hull.loa),
      });
    };
    await show(job);
    followJob(job, header, (doc) => show(doc).catch((e) => results.replaceChildren(problemBox(e))));
  }

  // ---------------------------------------------------------------- vessels

  async function vesselsPage(view) {
    document.title = "Vessels – dpcap";
    const vessels = await api("vessels");
    add(view, h("h1", {}, "Vessels"),
      table("The newest revision of each vessel; older revisions stay stored.",
        ["name", "revision", "thrusters", "description", "saved"],
        vessels.map((v) => h("tr", {},
          h("td", {}, h("a", { href: `#/vessels/${encodeURIComponent(v.name)}` }, v.name)),
          h("td", { class: "num" }, String(v.revision)), h("td", { class: "num" }, String(v.thrusters)),
          h("td", {}, v.description), h("td", {}, when(v.created_at)))),
        { id: "vessels-table" }));
  }

  // a value with its unit, or "–" when the vessel does not give it (a Level 1-only vessel has no
  // mass, motors, ...)
  const given = (x, unit) => (x === null || x === undefined ? "–" : unit ? `${x} ${unit}` : String(x));

  function vesselParameters(v) {
    const hull = v.hull;
    return h("div", { class: "row" },
      h("div", {}, h("h3", {}, "Hull and areas"), facts([
        ["description", v.description || "–"],
        ["Loa / Lpp", `${hull.loa} m / ${hull.lpp} m`], ["beam / draft", `${hull.beam} m / ${hull.draft} m`],
        ["mass", given(hull.mass, "kg")], ["yaw inertia Izz", given(hull.izz, "kg·m²")],
        ["Froude scale", String(v.froude_scale)],
        ["wind areas (frontal / lateral)", `${v.wind.frontal_area} m² / ${v.wind.lateral_area} m²`],
        ["water / air density", `${v.densities.water} / ${v.densities.air} kg/m³`],
      ])),
      h("div", {}, h("h3", {}, "Thrusters"), table(null,
        ["name", "kind", "x, y (m)", "D (m)", "power (kW)", "max thrust (N)", "slew (deg/s)", "drive"],
        v.thrusters.map((t) => h("tr", {}, h("td", {}, t.name), h("td", {}, t.kind), h("td", {}, `${t.x}, ${t.y}`),
          h("td", { class: "num" }, String(t.diameter)), h("td", { class: "num" }, given(t.power_kw)),
          h("td", { class: "num" }, given(t.max_thrust)),
          h("td", { class: "num" }, given(t.slew_rate_deg_s)), h("td", {}, t.motor ? `DC motor, ${t.motor.voltage_limit} V` : t.drive ? `electric, ${t.drive.power_limit_kw} kW` : "electric (estimated)"))),
        { id: "thrusters-table" })));
  }

  // ---------------------------------------------------------------- DNV-ST-0111 Level 1

  // The per-direction table: intact, each group lost, the worst case with its group, and what
  // binds at the limit (intact; worst case).
  function level1Table(r) {
    const cell = (n, wind) => h("td", { class: "num" }, `${n} `, h("span", { class: "muted" }, `(${fmt(wind, 1)} m/s)`));
    const worst = r.worst_case;
    const head = ["from (deg)", "intact", ...r.failures.map((f) => `${f.group} lost`)];
    if (worst) head.push("worst case", "worst group");
    head.push("binding, intact", worst ? "binding, worst case" : null);
    const rows = r.directions_deg.map((d, k) => {
      const decisive = worst ? r.failures.find((f) => f.group === worst.group[k]) : null;
      const binding = (details) => (details && details[k] ? details[k].binding.join(", ") || "–" : "–");
      return h("tr", {},
        h("td", { class: "num" }, fmt(d, 0)),
        cell(r.intact.dp_number[k], r.intact.limit_wind_mps[k]),
        r.failures.map((f) => cell(f.dp_number[k], f.limit_wind_mps[k])),
        worst ? [cell(worst.dp_number[k], worst.limit_wind_mps[k]), h("td", {}, worst.group[k])] : null,
        h("td", {}, binding(r.intact.details)),
        worst ? h("td", {}, binding(decisive && decisive.details)) : null);
    });
    return table("Per environment direction: DP number (limiting wind speed)", head.filter(Boolean), rows, { id: "level1-table" });
  }

  function level1Panel(name, revision) {
    const base = `${API}/vessels/${encodeURIComponent(name)}/level1`;
    const edition = h("select", {}, h("option", { value: "2021" }, "2021 (DNV-ST-0111, December 2021)"),
      h("option", { value: "2016" }, "2016 (DNVGL-ST-0111, July 2016)"));
    const body = h("div", { id: "level1-body", "aria-live": "polite" });
    let asked = 0;
    const load = async () => {
      const mine = ++asked;
      const query = `revision=${revision}&edition=${edition.value}`;
      body.replaceChildren(h("p", { class: "muted loading", id: "level1-loading", role: "status" },
        "Computing the Level 1 capability… (a second or so the first time; the result is then kept)"));
      let r;
      try {
        r = await api(`${base}?${query}`);
      } catch (e) {
        if (mine === asked) body.replaceChildren(problemBox(e));
        return;
      }
      if (mine !== asked || !body.isConnected) return;
      const figures = DpPlots.level1Figures(r);
      const numbers = h("div", { id: "plot-level1-numbers", class: "plot compass", role: "img", "aria-label": "DP number polar" });
      const wind = h("div", { id: "plot-level1-wind", class: "plot compass", role: "img", "aria-label": "limiting wind speed polar" });
      body.replaceChildren(
        h("p", { class: "notation" }, h("strong", { id: "level1-notation" }, r.notation),
          ` (edition ${r.edition}${r.worst_case ? "" : "; C and D NA: no redundancy groups"})`),
        h("p", {}, h("a", { id: "level1-report", href: `${base}?${query}&format=html`, download: `${name}-level1-${r.edition}.html` }, "Download report"),
          " (HTML, prints to PDF) · ",
          h("a", { href: `${base}?${query}&format=csv`, download: `${name}-level1-${r.edition}.csv` }, "CSV"), " · ",
          h("a", { href: `${base}?${query}`, download: `${name}-level1-${r.edition}.json` }, "JSON")),
        h("div", { class: "row" }, numbers, wind),
        level1Table(r));
      plot(numbers, figures.numbers);
      plot(wind, figures.wind);
    };
    edition.addEventListener("change", load);
    const panel = h("section", { class: "panel", id: "level1" }, h("h2", {}, "DNV-ST-0111 Level 1 capability"),
      h("p", { class: "muted" }, "Per environment direction the DP number (the highest row of Table 2-1 the vessel holds, with every row below) and the limiting wind speed; intact, after the loss of each redundancy group, and the worst case."),
      h("div", { class: "fields" }, field("level1-edition", "Edition", edition)), body);
    return { panel, load };
  }

  // ---------------------------------------------------------------- one weather state, a site

  // A panel that asks the API on its form's submit (and once at first): `ask` fetches and draws
  // into `body`, a later answer replacing an earlier one.
  function askingPanel(id, title, intro, fields, ask) {
    const body = h("div", { id: `${id}-body`, "aria-live": "polite" });
    const form = h("form", { id: `${id}-form` }, h("div", { class: "fields" }, fields),
      h("div", { class: "actions" }, h("button", { type: "submit", id: `${id}-submit` }, "Compute")));
    let asked = 0;
    const load = async () => {
      const mine = ++asked;
      try {
        const draw = await ask();
        if (mine === asked && body.isConnected) draw(body);
      } catch (e) {
        if (mine === asked) body.replaceChildren(problemBox(e));
      }
    };
    form.addEventListener("submit", (e) => {
      e.preventDefault();
      load();
    });
    const panel = h("section", { class: "panel", id }, h("h2", {}, title), h("p", { class: "muted" }, intro), form, body);
    return { panel, load };
  }

  const numberInput = (value, attrs) => h("input", Object.assign({ type: "number", value, step: "any", required: true }, attrs));

  // The thrust utilisation per heading at one weather state (`GET .../utilisation`), intact
  // and the worst failure; optionally each group lost.
  function utilisationPanel(name, revision) {
    const input = (id) => document.getElementById(id);
    const each = h("input", { type: "checkbox" });
    const fields = [
      field("util-wind", "Wind (m/s, 10 m, 1 h mean)", numberInput("20", { min: "0", max: "100" })),
      field("util-wind-from", "Wind from (deg, from north)", numberInput("90"), "waves and current from the same direction"),
      field("util-hs", "Hs (m)", numberInput("4", { min: "0", max: "40" })),
      field("util-tp", "Tp (s)", numberInput("8", { min: "0", max: "40" })),
      field("util-current", "Current (m/s)", numberInput("0.5", { min: "0", max: "10" })),
      field("util-headings", "Vessel headings (deg, from north)", h("input", { value: "0:350:10", required: true }), "from:to:step or a list"),
      field("util-each", "Each group lost", each, "beside intact and the worst case"),
    ];
    const ask = async () => {
      const q = new URLSearchParams({ revision, wind_mps: input("util-wind").value, wind_from_deg: input("util-wind-from").value,
        hs_m: input("util-hs").value, tp_s: input("util-tp").value, current_mps: input("util-current").value,
        headings: input("util-headings").value.replace(/\s+/g, ""), failures: "true" });
      const doc = await api(`vessels/${encodeURIComponent(name)}/utilisation?${q}`);
      return (body) => {
        const div = h("div", { id: "plot-utilisation", class: "plot compass", role: "img", "aria-label": "thrust utilisation per heading polar" });
        const best = (e) => (e.best_heading_deg === null ? "none holds" : `${fmt(e.best_heading_deg, 0)}° at ${fmt(100 * e.best_utilisation, 1)} %`);
        body.replaceChildren(h("p", { id: "utilisation-best" }, `Best heading intact: ${best(doc.intact)}`,
          doc.failures.map((f) => `; ${f.group} lost: ${best(f)}`), ". ", h("span", { class: "muted" }, doc.conventions)), div);
        plot(div, DpPlots.utilisationFigure(doc, each.checked));
      };
    };
    const p = askingPanel("utilisation", "Thrust utilisation at one weather state",
      "Per vessel heading the utilisation of Level 1's design load (1 / the largest scale of it the thrusters balance; at most 100 % holds), intact, after the worst single failure and, if asked, each group lost. Gaps: the thrusters cannot produce the load's direction.",
      fields, ask);
    each.addEventListener("change", p.load);
    return p;
  }

  // The Level 2-Site limiting wind per direction at Table 2-1's relation (`GET .../site-limits`).
  function siteLimitsPanel(name, revision) {
    const input = (id) => document.getElementById(id);
    const fields = [
      field("site-directions", "Wind directions (deg, from the bow)", h("input", { value: "0:350:10", required: true }), "from:to:step or a list"),
      field("site-waves-offset", "Waves off the wind (deg)", numberInput("0", { min: "-360", max: "360" }), "clockwise; 0: collinear"),
      field("site-current-offset", "Current off the wind (deg)", numberInput("0", { min: "-360", max: "360" })),
    ];
    const base = `${API}/vessels/${encodeURIComponent(name)}/site-limits`;
    const ask = async () => {
      const q = new URLSearchParams({ revision, directions: input("site-directions").value.replace(/\s+/g, ""),
        waves_offset_deg: input("site-waves-offset").value, current_offset_deg: input("site-current-offset").value, failures: "true" });
      const doc = await api(`${base}?${q}`);
      return (body) => {
        const div = h("div", { id: "plot-site-limits", class: "plot compass", role: "img", "aria-label": "limiting wind at the site polar" });
        body.replaceChildren(h("p", {}, "Answer: ", h("a", { href: `${base}?${q}`, download: `${name}-site-limits.json` }, "JSON"), " · ",
          h("a", { id: "site-limits-csv", href: `${base}?${q}&format=csv`, download: `${name}-site-limits.csv` }, "CSV"),
          h("span", { class: "muted" }, ` (a site's own relation: POST its rows, docs/api.md). ${doc.conventions}.`)), div);
        plot(div, DpPlots.siteLimitsFigure(doc));
      };
    };
    return askingPanel("site-limits", "Limiting wind at a site (Level 2-Site)",
      "Per wind direction (from, relative to the bow) the wind up to which the vessel holds, Hs, Tp and current rising with the wind as Table 2-1 relates them and coming from their offsets to it; intact and after the worst single failure. A direction that holds Table 2-1's strongest wind shows that wind.",
      fields, ask);
  }

  function vesselEditor(name, stored) {
    const text = h("textarea", { id: "vessel-json", rows: "22", spellcheck: "false" });
    text.value = JSON.stringify(stored.vessel, null, 2);
    const result = h("div", { id: "save-result", "aria-live": "polite" });
    const form = h("form", { class: "panel", id: "vessel-form" },
      h("h2", {}, "Edit"),
      field("vessel-json", `Definition of revision ${stored.revision} (JSON, SI units)`, text,
        "saving stores it as a new revision; the older ones stay, and so do their jobs"),
      h("div", { class: "actions" }, h("button", { type: "submit", id: "save-vessel" }, "Save as a new revision"), result));
    form.addEventListener("submit", async (e) => {
      e.preventDefault();
      let doc;
      try {
        doc = JSON.parse(text.value);
      } catch (err) {
        result.replaceChildren(h("div", { class: "problem", role: "alert" }, `Not JSON: ${err.message}`));
        return;
      }
      try {
        const saved = await api(`vessels/${encodeURIComponent(name)}`, "PUT", doc);
        navigate(`#/vessels/${encodeURIComponent(name)}?revision=${saved.revision}`, `Saved ${saved.name} as revision ${saved.revision}.`);
      } catch (err) {
        result.replaceChildren(problemBox(err));
      }
    });
    return form;
  }

  async function vesselJobs(name) {
    const jobs = await api(`jobs?vessel=${encodeURIComponent(name)}`);
    if (!jobs.length) return h("p", { class: "muted" }, "None yet.");
    return table(null, ["job", "kind", "revision", "status", "what"], jobs.map((j) => h("tr", {},
      h("td", {}, jobLink(j.id)), h("td", {}, j.kind), h("td", { class: "num" }, String(j.revision)),
      h("td", {}, statusCell(j)), h("td", {}, describeRequest(j), j.rerun_of ? [" (rerun of ", jobLink(j.rerun_of), ")"] : null))),
    { id: "vessel-jobs" });
  }

  function rerunPanel(name, onRerun) {
    const result = h("div", { id: "rerun-result", "aria-live": "polite" });
    const button = h("button", { type: "button", class: "secondary", id: "rerun-vessel" }, "Rerun this vessel's sweeps on its newest revision");
    button.addEventListener("click", async () => {
      try {
        const r = await api(`vessels/${encodeURIComponent(name)}/rerun`, "POST");
        result.replaceChildren(h("div", { class: "ok" },
          h("p", {}, `${r.jobs.length} sweep(s) rerun on revision ${r.revision}`, r.jobs.length ? ": " : ".",
            r.jobs.map((j, i) => [i ? ", " : "", jobLink(j.id), ` (${j.reused} of ${j.total} cases reused)`])),
          r.skipped.length ? h("ul", {}, r.skipped.map((s) => h("li", {}, jobLink(s.job), `: ${s.reason}`))) : null));
        await onRerun();
      } catch (err) {
        result.replaceChildren(problemBox(err));
      }
    });
    return h("section", { class: "panel" }, h("h2", {}, "Rerun"),
      h("p", {}, "Reruns every sweep of this vessel that is on an older revision and not rerun yet; unchanged cases reuse their results."),
      h("div", { class: "actions" }, button), result);
  }

  async function vesselPage(view, name, revision) {
    document.title = `${name} – dpcap`;
    const [stored, revs, jobs] = await Promise.all([
      api(`vessels/${encodeURIComponent(name)}${revision ? `?revision=${revision}` : ""}`),
      api(`vessels/${encodeURIComponent(name)}/revisions`),
      vesselJobs(name),
    ]);
    const newest = Math.max(...revs.revisions.map((r) => r.revision));
    const revLinks = h("ul", { id: "revisions" }, revs.revisions.map((r) => h("li", {},
      h("a", { href: `#/vessels/${encodeURIComponent(name)}?revision=${r.revision}`, "aria-current": r.revision === stored.revision ? "page" : null },
        `revision ${r.revision}`), ` saved ${when(r.created_at)}${r.revision === newest ? " (newest)" : ""}`)));
    const jobsBox = h("div", { id: "vessel-jobs-box" }, jobs);
    const refreshJobs = async () => jobsBox.replaceChildren(await vesselJobs(name));
    const level1 = level1Panel(name, stored.revision);
    const utilisation = utilisationPanel(name, stored.revision);
    const site = siteLimitsPanel(name, stored.revision);
    add(view, h("h1", {}, `Vessel ${name}, revision ${stored.revision} of ${newest}`),
      h("p", {}, h("a", { href: "#/vessels" }, "← all vessels")),
      h("h2", {}, "Revisions"), revLinks,
      h("h2", {}, "Parameters"), vesselParameters(stored.vessel),
      level1.panel, utilisation.panel, site.panel,
      vesselEditor(name, stored), rerunPanel(name, refreshJobs),
      h("h2", {}, "Jobs on this vessel"), jobsBox);
    // the computations may take a moment: the page is complete without them, the panels say so
    level1.load();
    utilisation.load();
    site.load();
  }

  // ---------------------------------------------------------------- router

  const routes = [
    [/^#\/jobs$/, jobsPage],
    [/^#\/jobs\/(\d+)$/, jobPage],
    [/^#\/jobs\/(\d+)\/cases\/(\d+)$/, casePage],
    [/^#\/jobs\/(\d+)\/variants\/(\d+)$/, variantPage],
    [/^#\/vessels$/, vesselsPage],
    [/^#\/vessels\/([^/?]+)(?:\?revision=(\d+))?$/, vesselPage],
  ];

  function markNav(hash) {
    for (const a of document.querySelectorAll("[data-nav]")) {
      if (hash.startsWith(`#/${a.dataset.nav}`)) a.setAttribute("aria-current", "page");
      else a.removeAttribute("aria-current");
    }
  }

  async function route(focus) {
    for (const fn of leaving) fn();
    leaving = [];
    const main = document.getElementById("main");
    for (const p of main.querySelectorAll(".js-plotly-plot")) Plotly.purge(p);
    const hash = location.hash || "#/jobs";
    markNav(hash);
    const view = h("div", { class: "view", "data-route": hash }, h("p", { class: "muted" }, "Loading…"));
    main.replaceChildren(view);
    const found = routes.map(([re, page]) => [hash.match(re), page]).find(([m]) => m);
    const loading = view.firstChild;
    try {
      if (!found) throw new Error(`no page ${hash}`);
      const [match, page] = found;
      await page(view, ...match.slice(1).map((x) => (x === undefined ? undefined : decodeURIComponent(x))));
    } catch (e) {
      add(view, h("h1", {}, "Could not show this page"), problemBox(e), h("p", {}, h("a", { href: "#/jobs" }, "Jobs")));
    }
    loading.remove();
    view.dataset.ready = "true"; // the page is complete (tests wait for this)
    if (focus) main.focus();
  }

  function start() {
    const input = document.getElementById("token");
    input.value = token();
    input.addEventListener("change", () => sessionStorage.setItem("dpcap-token", input.value.trim()));
    document.getElementById("token-form").addEventListener("submit", (e) => e.preventDefault());
    // the skip link must not become a route
    document.querySelector(".skip").addEventListener("click", (e) => {
      e.preventDefault();
      document.getElementById("main").focus();
    });
    window.addEventListener("hashchange", () => {
      const status = document.getElementById("status");
      status.className = "";
      status.replaceChildren(nextFlash || "");
      nextFlash = null;
      route(true);
    });
    if (!location.hash) history.replaceState(null, "", "#/jobs");
    route(false);
  }

  start();
})();
