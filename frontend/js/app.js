// CalmBerth dashboard: studies, wave climate, berths and scenarios, allowable heights, workability.
// State: S.study is the edited study (the documented study format); S.saved its last saved JSON.
// Every valid edit recomputes the workability with the stateless POST /api/v1/workability
// (debounced); Save stores the study with PUT /api/v1/ports/{id}/study. An invalid grid is never
// sent or saved.

import { api, ApiError } from "./api.js";
import { t, tIn, lang, setLang, onLangChange, applyStatic, LANGS, fmt, fmtInt } from "./i18n.js";
import { EditableGrid, parseCellText } from "./tablegrid.js";
import * as charts from "./charts.js";
import * as computed from "./computed.js";
import * as timeseries from "./timeseries.js"; // the "Time series" tab (docs/downtime.md)
import { $, h } from "./dom.js";
import { askConflict } from "./conflict.js"; // security13: someone else saved (412)

const DEBOUNCE_MS = 60;
const METHODS = ["standard_limit", "allowable_height"];
const TABS = ["workability", "climate", "berths", "allowable", "timeseries"];

const S = {
  ports: [], portId: null, study: null, saved: null, result: null, resultError: null, computing: false,
  gridTexts: {}, gridErrors: {}, formErrors: new Map(), shipTypes: [], shipCache: new Map(), tableCache: new Map(),
  computedTables: new Map(), // id -> summary of the stored computed tables the berths use (quick preview?)
  tab: "workability", dir: null, detail: {}, editor: null, alBerth: null, alSource: "published", job: null,
  seq: 0, timer: null, abort: null, editAt: null,
};
const perf = (window.__calmberth = { openMs: null, updates: [], lastUpdateMs: null, lastNetworkMs: null, renders: 0 });


// ---------------------------------------------------------------- helpers -----------------

function clone(x) { return JSON.parse(JSON.stringify(x)); }
function isDirty() { return S.study && JSON.stringify(S.study) !== S.saved; }
function invalidCount() { return Object.values(S.gridErrors).reduce((a, b) => a + b, 0) + S.formErrors.size; }

function binLabel(b, digits) {
  return b[1] === null ? `≥ ${fmt(b[0], digits)}` : `${fmt(b[0], digits)}–${fmt(b[1], digits)}`;
}
function hLabels(c) { return c.height_bins_m.map((b) => binLabel(b, 1)); }
function pLabels(c) { return c.period_bins_s.map((b) => binLabel(b, 0)); }

/** The placeholder climate of a new study: every direction's time in the lowest height and period bin only. */
function isPlaceholderClimate(c) {
  return c.directions.every((d) => (c.joint_distribution_percent[d] || []).every((row, i) => row.every((v, j) => v === 0 || (i === 0 && j === 0))));
}
/** The study's description as shown: Port A's seeded description is translated, any other as entered. */
function descriptionText(desc) {
  return desc && desc === tIn("en", "example.port_a.description") ? t("example.port_a.description") : desc;
}
function scLabel(sc) {
  const defaults = { before_breakwater: "Before breakwater", after_breakwater: "After breakwater" };
  if (defaults[sc.name] && (!sc.label || sc.label === defaults[sc.name])) return t(`scenario.${sc.name}`);
  return sc.label || sc.name;
}
function scenarioByName(name) { return S.study.scenarios.find((s) => s.name === name); }

function shipTypeInfo(key) { return S.shipTypes.find((x) => x.key === key); }
function shipTypeName(key) { const st = shipTypeInfo(key); return st ? (lang() === "ja" ? st.name_ja : st.name_en) : key; }
function fmtSize(v) { return fmtInt(v); }
function shipLabel(b) {
  if (b.custom_ship) return b.custom_ship.name;
  const st = shipTypeInfo(b.ship.ship_type);
  return `${shipTypeName(b.ship.ship_type)} ${fmtSize(b.ship.size)} ${st ? st.size_unit : "DWT"}`;
}
function anglesOf(b, dirs) {
  return Object.fromEntries(dirs.map((d) => [d, typeof b.wave_angle_deg === "object" ? b.wave_angle_deg[d] : b.wave_angle_deg]));
}
function toast(msg, isError = false) {
  const el = $("#toast");
  el.textContent = msg;
  el.className = `toast show${isError ? " error" : ""}`;
  clearTimeout(toast.timer);
  toast.timer = setTimeout(() => { el.className = "toast"; }, isError ? 6000 : 2500);
}
function errorText(e) {
  if (e instanceof ApiError) {
    const d = (e.details || []).map((x) => (x.field ? `${x.field}: ${x.problem}` : x.problem));
    return d.length ? d.join("; ") : e.message;
  }
  return e && e.message ? e.message : String(e);
}
function fmtDuration(s) {
  if (s === null || s === undefined || !Number.isFinite(s)) return "?";
  if (s < 90) return t("time.s", { n: Math.round(s) });
  if (s < 5400) return t("time.min", { n: Math.round(s / 60) });
  return t("time.h", { n: (s / 3600).toFixed(1) });
}
function withUnit(input, unit) { return h("span", { class: "with-unit" }, input, h("span", { class: "unit" }, unit)); }

async function shipCase(type, size) {
  const k = `${type}/${size}`;
  if (!S.shipCache.has(k)) S.shipCache.set(k, api.ship(type, size));
  return S.shipCache.get(k);
}
async function publishedTable(type, size, errata) {
  const k = `${type}/${size}/${errata}`;
  if (!S.tableCache.has(k)) S.tableCache.set(k, api.publishedTable(type, size, errata));
  return S.tableCache.get(k);
}

// ---------------------------------------------------------------- dialogs -----------------

function dialog({ title, body, okText, danger = false, onOk }) {
  const dlg = $("#dlg");
  const err = h("p", { class: "banner error", hidden: true, role: "alert" });
  const form = h("form", { method: "dialog" },
    h("h2", { id: "dlg-title", text: title }), ...body, err,
    h("div", { class: "dlg-actions" },
      h("button", { type: "button", class: "btn", value: "cancel", "data-role": "cancel", onclick: () => dlg.close("cancel"), text: t("dlg.cancel") }),
      h("button", { type: "submit", class: `btn ${danger ? "danger" : "primary"}`, value: "ok", "data-role": "ok", text: okText || t("dlg.ok") })));
  form.addEventListener("submit", async (e) => {
    e.preventDefault();
    try {
      const msg = await onOk(form);
      if (msg) { err.textContent = msg; err.hidden = false; return; }
      dlg.close("ok");
    } catch (ex) { err.textContent = errorText(ex); err.hidden = false; }
  });
  dlg.replaceChildren(form);
  dlg.showModal();
  const first = form.querySelector("input, select");
  (first || form.querySelector("[data-role=ok]")).focus();
  if (first && first.select) first.select();
  return new Promise((resolve) => dlg.addEventListener("close", () => resolve(dlg.returnValue), { once: true }));
}
function textField(id, label, value = "", { required = true, multiline = false } = {}) {
  const inp = multiline ? h("textarea", { id, name: id, rows: 4, required }) : h("input", { id, name: id, type: "text", value, required });
  if (multiline) inp.value = value;
  return h("div", { class: "field" }, h("label", { for: id, text: label }), inp);
}
async function confirmDiscard() {
  if (!isDirty()) return true;
  const r = await dialog({ title: t("dlg.unsaved_title"), body: [h("p", { text: t("dlg.unsaved_msg", { name: S.study.name }) })],
    okText: t("dlg.discard"), danger: true, onOk: () => null });
  return r === "ok";
}

// ---------------------------------------------------------------- studies -----------------

async function loadPorts() { S.ports = await api.ports(); renderStudyList(); }

function renderStudyList() {
  const ul = $("#study-list");
  ul.replaceChildren();
  if (!S.ports.length) ul.append(h("li", { class: "muted", text: t("studies.empty") }));
  for (const p of S.ports) {
    ul.append(h("li", {}, h("button", {
      type: "button", "aria-current": p.id === S.portId ? "true" : "false", dataset: { portId: p.id },
      onclick: () => navigate(p.id, S.tab),
    }, h("span", { class: "s-name", text: p.name }),
    h("span", { class: "s-meta", text: t("studies.summary", { berths: p.berth_count, scenarios: p.scenario_count, dirs: p.directions.length }) }))));
  }
  const none = S.portId === null;
  ["#btn-rename", "#btn-duplicate", "#btn-delete"].forEach((s) => { $(s).disabled = none; });
}

async function newStudy() {
  if (!(await confirmDiscard())) return;
  const r = await dialog({
    title: t("dlg.new_title"),
    body: [
      textField("new-name", t("dlg.new_name"), lang() === "ja" ? "新しい港" : "New port"),
      textField("new-dirs", t("dlg.new_directions"), "E, ESE, SE, SSE"),
      textField("new-desc", t("dlg.new_description"), "", { required: false }),
      h("div", { class: "field" }, h("span", { class: "lbl", text: t("dlg.new_hbins") }),
        h("div", { class: "form-row nowrap", id: "new-hbins-row" },
          withUnit(h("input", { id: "new-hw", type: "number", step: "0.1", min: "0.1", value: "0.5", "aria-label": t("dlg.new_hbins_width") }), "m"),
          h("span", { text: "×" }), h("input", { id: "new-hn", type: "number", min: "1", max: "40", value: "11", "aria-label": t("dlg.new_hbins_count") }))),
      textField("new-pedges", t("dlg.new_pbins"), "0, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15"),
      h("p", { class: "hint", text: t("dlg.new_note") }),
    ],
    onOk: async (form) => {
      const name = $("#new-name", form).value.trim();
      if (!name) return t("dlg.name_required");
      const dirs = $("#new-dirs", form).value.split(/[,、\s]+/).map((s) => s.trim()).filter(Boolean);
      const w = Number($("#new-hw", form).value), n = Math.round(Number($("#new-hn", form).value));
      const edges = $("#new-pedges", form).value.split(/[,\s]+/).filter(Boolean).map(Number);
      if (!dirs.length || !(w > 0) || !(n >= 1) || edges.length < 2 || edges.some((x) => !Number.isFinite(x))) return t("err.positive");
      const hb = [...Array(n).keys()].map((i) => [+(i * w).toFixed(3), i === n - 1 ? null : +((i + 1) * w).toFixed(3)]);
      const pb = edges.slice(1).map((e, i) => [edges[i], e]);
      const share = +(100 / dirs.length).toFixed(6);
      const jd = Object.fromEntries(dirs.map((d) => [d, hb.map((_, i) => pb.map((_, j) => (i === 0 && j === 0 ? share : 0)))]));
      const study = {
        format_version: 1, name, description: $("#new-desc", form).value.trim(),
        wave_climate: { directions: dirs, height_bins_m: hb, period_bins_s: pb, joint_distribution_percent: jd },
        berths: [{ name: "B1", ship: { ship_type: "general_cargo", size: 10000 }, wave_angle_deg: 45, allowable_heights: { source: "published" } }],
        scenarios: [{ name: "existing", label: "Existing layout", wave_height_ratio: { B1: Object.fromEntries(dirs.map((d) => [d, 0.5])) } }],
        options: {},
      };
      const p = await api.createPort(study);
      S.saved = null; S.study = null;
      await loadPorts();
      navigate(p.id, "climate");
      return null;
    },
  });
  return r;
}

/** Name and description of the current study (PATCH /ports/{id}; the working copy follows). */
async function editStudy() {
  const p = S.ports.find((x) => x.id === S.portId);
  if (!p || !S.study) return;
  await dialog({
    title: t("dlg.rename_title"),
    body: [textField("rename-name", t("dlg.new_name"), S.study.name),
      textField("rename-desc", t("dlg.new_description"), S.study.description || "", { required: false, multiline: true })],
    onOk: async (form) => {
      const name = $("#rename-name", form).value.trim();
      const description = $("#rename-desc", form).value.trim();
      if (!name) return t("dlg.name_required");
      await api.patchPort(p.id, { name, description });
      const apply = (st) => { st.name = name; st.description = description; };
      const wasDirty = isDirty();
      if (S.study) {
        apply(S.study);
        if (!wasDirty) S.saved = JSON.stringify(S.study);
        else { const sv = JSON.parse(S.saved); apply(sv); S.saved = JSON.stringify(sv); }
      }
      await loadPorts();
      renderHead();
      return null;
    },
  });
}

async function duplicateStudy() {
  const p = S.ports.find((x) => x.id === S.portId);
  if (!p) return;
  if (!(await confirmDiscard())) return;
  await dialog({
    title: t("dlg.duplicate_title"), body: [textField("dup-name", t("dlg.new_name"), `${p.name} ${t("dlg.copy_suffix")}`)],
    onOk: async (form) => {
      const name = $("#dup-name", form).value.trim();
      if (!name) return t("dlg.name_required");
      const c = await api.duplicate(p.id, name);
      S.saved = null; S.study = null;
      await loadPorts();
      navigate(c.id, S.tab);
      return null;
    },
  });
}

async function deleteStudy() {
  const p = S.ports.find((x) => x.id === S.portId);
  if (!p) return;
  await dialog({
    title: t("dlg.delete_title"), body: [h("p", { text: t("dlg.delete_msg", { name: p.name }) })], okText: t("studies.delete"), danger: true,
    onOk: async () => {
      await api.deletePort(p.id);
      S.portId = null; S.study = null; S.saved = null; S.result = null;
      await loadPorts();
      if (S.ports.length) navigate(S.ports[0].id, S.tab); else { location.hash = ""; renderMain(); }
      return null;
    },
  });
}

// ---------------------------------------------------------------- routing / open ----------

function navigate(id, tab) { location.hash = `#/study/${id}/${tab || "workability"}`; }

async function onRoute() {
  const m = location.hash.match(/^#\/study\/(\d+)(?:\/(\w+))?/);
  if (!m) {
    if (S.ports.length) navigate(S.ports[0].id, "workability"); else renderMain();
    return;
  }
  const id = Number(m[1]);
  const tab = TABS.includes(m[2]) ? m[2] : "workability";
  if (id !== S.portId || !S.study) {
    if (S.study && id !== S.portId && !(await confirmDiscard())) { navigate(S.portId, S.tab); return; }
    S.tab = tab;
    await openStudy(id);
  } else if (tab !== S.tab) {
    S.tab = tab;
    renderTabs(); renderTab();
  }
}

async function openStudy(id) {
  const t0 = performance.now();
  S.portId = id; S.result = null; S.resultError = null; S.gridTexts = {}; S.gridErrors = {}; S.formErrors = new Map();
  S.editor = null; S.detail = {}; S.alBerth = null; S.job = null;
  renderStudyList();
  try {
    const [study, result] = await Promise.all([api.study(id), api.portWorkability(id).catch((e) => ({ __error: e }))]);
    if (S.portId !== id) return;
    S.study = study; S.saved = JSON.stringify(study);
    S.dir = study.wave_climate.directions[0];
    if (result.__error) S.resultError = result.__error; else S.result = result;
    try { localStorage.setItem("calmberth.lastStudy", String(id)); } catch (_) { /* ignore */ }
    renderMain();
    perf.openMs = performance.now() - t0;
    document.body.dataset.openMs = perf.openMs.toFixed(1);
    loadComputedSummaries();
  } catch (e) {
    S.study = null;
    $("#main").replaceChildren(h("p", { class: "banner error", role: "alert", text: errorText(e) }));
    if (e instanceof ApiError && e.status === 404) { await loadPorts(); }
  }
}

// ---------------------------------------------------------------- live compute ------------

function touched() {
  S.editAt = S.editAt ?? performance.now();
  loadComputedSummaries();
  renderHead();
  scheduleCompute();
}

function scheduleCompute() {
  clearTimeout(S.timer);
  if (invalidCount()) { renderLive(); return; }
  S.timer = setTimeout(compute, DEBOUNCE_MS);
  renderLive();
}

async function compute() {
  if (invalidCount()) return;
  const seq = ++S.seq;
  if (S.abort) S.abort.abort();
  S.abort = new AbortController();
  S.computing = true;
  const tNet = performance.now();
  try {
    const r = await api.workability(S.study, S.abort.signal);
    if (seq !== S.seq) return;
    S.result = r; S.resultError = null;
    perf.lastNetworkMs = performance.now() - tNet;
  } catch (e) {
    if (e.name === "AbortError") return;
    if (seq !== S.seq) return;
    S.resultError = e;
  }
  S.computing = false;
  renderHead(); renderLive();
  if (S.tab === "workability") renderWorkabilityResults();
  if (S.editAt !== null) {
    const ms = performance.now() - S.editAt;
    perf.lastUpdateMs = ms; perf.updates.push({ ms, networkMs: perf.lastNetworkMs });
    document.body.dataset.lastUpdateMs = ms.toFixed(1);
    S.editAt = null;
  }
  document.body.dataset.computeSeq = String(seq);
}

async function save() {
  if (!isDirty() || invalidCount() || S.resultError) return;
  const st = $("#save-status");
  if (st) { st.textContent = t("study.saving"); }
  try {
    await api.putStudy(S.portId, S.study);
    S.saved = JSON.stringify(S.study);
    await loadPorts();
    toast(t("study.saved_ok"));
  } catch (e) {
    // ---- security13: a guarded save lost against someone else's (412): reload theirs or keep mine
    if (e instanceof ApiError && e.status === 412) {
      const latest = await api.revisions(S.portId).then((r) => r[0]).catch(() => null);
      const choice = await askConflict(latest);
      if (choice === "reload") { S.study = null; await openStudy(S.portId); return; }
      if (choice === "keep") {
        await api.putStudy(S.portId, S.study, { force: { etag: e.etag } });
        S.saved = JSON.stringify(S.study);
        await loadPorts();
        toast(t("study.saved_ok"));
        renderHead(); renderLive();
        return;
      }
    }
    // ---- end security13
    S.resultError = e;
    toast(t("err.server", { msg: errorText(e) }), true);
  }
  renderHead(); renderLive();
}

async function discard() {
  if (!isDirty() && !invalidCount()) return;
  const id = S.portId;
  S.study = null;
  await openStudy(id);
}

// ---------------------------------------------------------------- main layout -------------

function renderMain() {
  const main = $("#main");
  if (!S.study) {
    main.replaceChildren(h("p", { class: "muted", text: S.ports.length ? t("app.loading") : t("studies.none_selected") }));
    return;
  }
  main.replaceChildren(
    h("div", { class: "study-head", id: "study-head" }),
    h("section", { class: "panel live", id: "live", "aria-live": "polite" }),
    h("div", { class: "tabs", role: "tablist", id: "tabs" }),
    h("section", { id: "tab-body", role: "tabpanel" }),
  );
  renderHead(); renderLive(); renderTabs(); renderTab();
}

function renderHead() {
  const el = $("#study-head");
  if (!el || !S.study) return;
  const n = invalidCount();
  const dirty = isDirty();
  let cls = "saved", text = t("study.saved");
  if (n) { cls = "invalid"; text = t("study.invalid"); }
  else if (S.resultError && dirty) { cls = "invalid"; text = t("study.server_invalid"); }
  else if (dirty) { cls = "dirty"; text = t("study.unsaved"); }
  const desc = descriptionText(S.study.description);
  el.replaceChildren(
    h("div", {},
      h("div", { class: "title-row" }, h("h1", { id: "study-name", text: S.study.name }),
        h("button", { type: "button", class: "btn link small", id: "btn-edit-head", title: t("study.edit_hint"), onclick: editStudy, text: t("study.edit") })),
      h("div", { class: `desc${desc ? "" : " muted"}`, id: "study-desc", text: desc || t("study.no_description") }),
      // the report and exports are of the stored study (docs/report.md): say so, loudly while edits are unsaved
      h("div", { class: "head-links" },
        h("a", { class: "btn small", id: "btn-report", href: `/api/v1/ports/${S.portId}/report.pdf?lang=${lang()}`, target: "_blank",
          rel: "noopener", title: t("study.report_hint"), text: t("study.report") }),
        h("a", { class: "btn small", id: "btn-export-csv", href: `/api/v1/ports/${S.portId}/workability/export.csv`,
          download: "", title: t("study.export_hint"), text: t("study.export_csv") }),
        h("a", { class: "btn small", id: "btn-export-xlsx", href: `/api/v1/ports/${S.portId}/workability/export.xlsx`,
          download: "", title: t("study.export_hint"), text: t("study.export_xlsx") }),
        h("span", { id: "dl-version", class: `dl-note${dirty || n ? " unsaved" : ""}`, "data-state": dirty || n ? "unsaved" : "saved",
          text: dirty || n ? t("study.dl_unsaved") : t("study.dl_saved") }))),
    h("div", { class: "save-area" },
      h("span", { id: "save-status", class: `status ${cls}`, text, "data-state": cls }),
      h("button", { type: "button", class: "btn", id: "btn-discard", disabled: !dirty && !n, onclick: discard, text: t("study.discard") }),
      h("button", { type: "button", class: "btn primary", id: "btn-save", disabled: !dirty || !!n || !!S.resultError,
        onclick: save, text: t("study.save"), title: "Ctrl+S" })),
  );
}

function resultFor(berth, scenario, method) {
  return S.result && S.result.results.find((r) => r.berth === berth && r.scenario === scenario && r.method === method);
}

/** A berth whose allowable heights come from a quick-preview computed table: its results are preliminary. */
function isPreliminary(berthName) {
  const b = S.study.berths.find((x) => x.name === berthName);
  if (!b || b.allowable_heights.source !== "computed") return false;
  const tbl = S.computedTables.get(b.allowable_heights.table_id);
  return !!tbl && computed.isQuick(tbl);
}
function preliminaryBadge(berthName) {
  return isPreliminary(berthName) ? h("span", { class: "badge warn prelim", title: t("wk.preliminary_tip"), text: t("wk.preliminary") }) : null;
}
/** The summaries of the computed tables the berths use (to mark quick previews); re-renders when new ones arrive. */
async function loadComputedSummaries() {
  const ids = S.study.berths.filter((b) => b.allowable_heights.source === "computed").map((b) => b.allowable_heights.table_id);
  if (!ids.length || ids.every((id) => S.computedTables.has(id))) return;
  try {
    const list = await api.tables("computed");
    list.forEach((x) => S.computedTables.set(x.id, x));
    renderLive(); renderTabs();
    if (["workability", "berths"].includes(S.tab)) renderTab();
  } catch (_) { /* the marks are missing, the results are still shown */ }
}

/** A server validation detail in the planner's words, with the place it points at. */
function explainDetail(d) {
  const f = d.field || "";
  const c = S.study.wave_climate;
  let m;
  if (f === "body.wave_climate.joint_distribution_percent" && (m = /total ([\d.]+) %/.exec(d.problem || ""))) {
    const tol = (S.study.options && S.study.options.total_tolerance_percent) ?? 1.0;
    return { where: t("err.where_total"), problem: t("err.total_off", { total: m[1], tol }), tab: "climate", normalise: true };
  }
  if ((m = /^body\.wave_climate\.joint_distribution_percent\.([^.]+)\.(\d+)\.(\d+)$/.exec(f))) {
    const [r, k] = [Number(m[2]), Number(m[3])];
    return { where: t("err.where_cell", { dir: m[1], row: r + 1, col: k + 1, h: hLabels(c)[r] ?? "?", p: pLabels(c)[k] ?? "?" }), problem: d.problem, tab: "climate", dir: m[1] };
  }
  if ((m = /^body\.wave_climate\.joint_distribution_percent\.([^.]+)$/.exec(f))) return { where: t("err.where_dir", { dir: m[1] }), problem: d.problem, tab: "climate", dir: m[1] };
  if ((m = /^body\.scenarios\.(\d+)\.wave_height_ratio\.([^.]+)\.([^.]+)$/.exec(f))) {
    const sc = S.study.scenarios[Number(m[1])];
    return { where: t("err.where_ratio", { scenario: sc ? scLabel(sc) : m[1], berth: m[2], dir: m[3] }), problem: d.problem, tab: "berths",
      focus: sc ? `input[data-scenario="${sc.name}"][data-berth="${m[2]}"][data-dir="${m[3]}"]` : null };
  }
  if ((m = /^body\.scenarios\.(\d+)/.exec(f))) {
    const sc = S.study.scenarios[Number(m[1])];
    return { where: t("err.where_ratios", { scenario: sc ? scLabel(sc) : m[1] }), problem: d.problem, tab: "berths" };
  }
  if ((m = /^body\.berths\.(\d+)/.exec(f))) {
    const b = S.study.berths[Number(m[1])];
    return { where: t("err.where_berth", { berth: b ? b.name : m[1] }), problem: d.problem, tab: "berths" };
  }
  if ((m = /^body\.options\.(\w+)/.exec(f))) return { where: t("err.where_option", { name: m[1] }), problem: d.problem };
  return { where: t("err.where_study"), problem: d.problem || d.message };
}

function goTo(x) {
  if (x.dir) S.dir = x.dir;
  if (x.tab && x.tab !== S.tab) navigate(S.portId, x.tab);
  else renderTab();
  if (x.focus) setTimeout(() => document.querySelector(x.focus)?.focus(), 60);
}

/** Scale every direction's distribution so that the total is 100 % (a local edit). */
function normaliseClimate() {
  const c = S.study.wave_climate;
  const total = c.directions.reduce((a, d) => a + dirShare(d), 0);
  if (!(total > 0)) return;
  const f = 100 / total;
  for (const d of c.directions) {
    c.joint_distribution_percent[d] = c.joint_distribution_percent[d].map((r) => r.map((v) => +(v * f).toPrecision(12)));
    delete S.gridTexts[d];
  }
  toast(t("clim.normalised", { f: fmt(f, 4), total: fmt(total, 2) }));
  touched(); renderTab();
}
function normaliseButton(total) {
  return h("button", { type: "button", class: "btn small", "data-role": "normalise", title: t("clim.normalise_hint", { total: fmt(total, 2) }),
    onclick: normaliseClimate, text: t("clim.normalise") });
}

function renderLive() {
  const el = $("#live");
  if (!el || !S.study) return;
  const n = invalidCount();
  el.classList.toggle("stale", !!n || !!S.resultError);
  const tbl = h("table", { id: "live-table" });
  const head = tbl.createTHead().insertRow();
  head.append(h("th", { text: "" }));
  S.study.berths.forEach((b) => head.append(h("th", {}, b.name, preliminaryBadge(b.name))));
  const tb = tbl.createTBody();
  for (const sc of S.study.scenarios) {
    const tr = tb.insertRow();
    tr.append(h("th", { text: scLabel(sc) }));
    for (const b of S.study.berths) {
      const std = resultFor(b.name, sc.name, "standard_limit"), al = resultFor(b.name, sc.name, "allowable_height");
      tr.append(h("td", { class: "pair", dataset: { berth: b.name, scenario: sc.name } },
        h("span", { class: "std", "data-method": "standard_limit", text: std ? fmt(std.workability_percent) : "–" }),
        " / ",
        h("span", { class: "allow", "data-method": "allowable_height", text: al ? `${fmt(al.workability_percent)} %` : "–" })));
    }
  }
  // no timings here: they are for the tests and the benchmark (window.__calmberth, body[data-last-update-ms])
  const meta = h("div", { class: "live-meta" },
    h("span", { class: "live-title", text: t("live.title") }),
    h("span", { class: "live-legend" }, h("span", {}, h("i", { class: "dot std" }), t("live.std")), h("span", {}, h("i", { class: "dot allow" }), t("live.allow"))),
    S.computing ? h("span", { text: t("live.updating") }) : null);
  const msgs = h("div", { class: "live-msgs" });
  if (n) msgs.append(h("p", { class: "banner warn", id: "live-stale", text: t("live.stale") }));
  if (S.resultError) {
    const details = S.resultError.details && S.resultError.details.length ? S.resultError.details : [{ problem: S.resultError.message }];
    msgs.append(h("div", { class: "banner error", id: "result-error", role: "alert" },
      h("strong", { text: t("err.study_invalid") }),
      h("ul", {}, ...details.map((d) => {
        const x = explainDetail(d);
        const total = S.study.wave_climate.directions.reduce((a, dd) => a + dirShare(dd), 0);
        return h("li", { dataset: { field: d.field || "" } }, h("b", { text: `${x.where}: ` }), x.problem, " ",
          x.tab ? h("button", { type: "button", class: "btn link small", "data-role": "show", onclick: () => goTo(x), text: t("err.show") }) : null,
          x.normalise ? normaliseButton(total) : null);
      }))));
  }
  el.replaceChildren(meta, tbl, msgs);
  renderHold();
}

/** Everything derived from the inputs is visibly on hold while they are invalid. */
function renderHold() {
  const el = $("#wk-results");
  if (!el) return;
  const n = invalidCount();
  const hold = !!n || !!S.resultError;
  el.classList.toggle("on-hold", hold);
  el.setAttribute("aria-disabled", hold ? "true" : "false");
  let banner = $("#wk-hold");
  if (!hold) { banner?.remove(); return; }
  const text = t("hold.banner", { reason: n ? t("hold.cells", { n }) : t("hold.server") });
  if (!banner) { banner = h("p", { class: "banner warn hold-banner", id: "wk-hold", role: "status" }); el.before(banner); }
  banner.textContent = text;
}

function renderTabs() {
  const el = $("#tabs");
  if (!el) return;
  el.replaceChildren(...TABS.map((k) => h("button", {
    type: "button", role: "tab", id: `tab-${k}`, "aria-selected": S.tab === k ? "true" : "false", "aria-controls": "tab-body",
    tabindex: S.tab === k ? "0" : "-1",
    onclick: () => navigate(S.portId, k),
    onkeydown: (e) => {
      const i = TABS.indexOf(k);
      if (e.key === "ArrowRight" || e.key === "ArrowLeft") {
        const nk = TABS[(i + (e.key === "ArrowRight" ? 1 : TABS.length - 1)) % TABS.length];
        navigate(S.portId, nk);
        setTimeout(() => $(`#tab-${nk}`)?.focus(), 30);
      }
    },
    text: t(`tabs.${k}`),
  })));
}

function renderTab() {
  const el = $("#tab-body");
  if (!el) return;
  el.setAttribute("aria-labelledby", `tab-${S.tab}`);
  el.replaceChildren();
  if (isPlaceholderClimate(S.study.wave_climate)) el.append(h("p", { class: "banner info", id: "placeholder-banner", text: t("study.placeholder_climate") }));
  ({ workability: renderWorkability, climate: renderClimate, berths: renderBerths, allowable: renderAllowable,
    timeseries: (e) => timeseries.render(e, { portId: S.portId, study: S.study, scLabel, toast, // the saved study's series
      confirm: async (title, msg) => (await dialog({ title, body: [h("p", { text: msg })], danger: true, onOk: () => null })) === "ok" }) })[S.tab](el);
  perf.renders++;
}

// ---------------------------------------------------------------- workability tab ---------

function renderWorkability(el) {
  el.append(h("div", { id: "wk-results" }));
  renderWorkabilityResults();
  renderHold();
}

function renderWorkabilityResults() {
  const el = $("#wk-results");
  if (!el) return;
  if (!S.result) { el.replaceChildren(h("p", { class: "muted", text: S.resultError ? "" : t("app.loading") })); return; }
  const res = S.result;
  const target = res.options.target_percent;
  if (perf.resultsShownAt === undefined) perf.resultsShownAt = performance.now();
  const tbl = h("table", { class: "data", id: "wk-table" });
  const thead = tbl.createTHead();
  const g = thead.insertRow(); g.className = "group";
  g.append(h("th", { colspan: 3, text: "" }), h("th", { colspan: 2, class: "sep-left", text: t("wk.standard") }), h("th", { colspan: 2, class: "sep-left", text: t("wk.allowable") }));
  const hr = thead.insertRow();
  [t("wk.berth"), t("wk.ship"), t("wk.scenario")].forEach((x) => hr.append(h("th", { text: x })));
  for (let i = 0; i < 2; i++) hr.append(h("th", { class: "num sep-left", text: t("wk.workability") }), h("th", { class: "num", text: t("wk.downtime") }));
  const tb = tbl.createTBody();
  const bars = [];
  for (const b of S.study.berths) {
    const info = res.berths[b.name];
    for (const sc of S.study.scenarios) {
      const tr = tb.insertRow();
      tr.dataset.berth = b.name; tr.dataset.scenario = sc.name;
      tr.append(h("th", { scope: "row" }, b.name, preliminaryBadge(b.name)),
        h("td", {}, shipLabel(b), h("div", { class: "muted", style: "font-size:11.5px", text: info ? t("wk.limit_m", { limit: info.standard_limit_m }) : "" })),
        h("td", { text: scLabel(sc) }));
      const row = { berth: b.name, scenarioLabel: scLabel(sc) };
      for (const m of METHODS) {
        const r = resultFor(b.name, sc.name, m);
        if (!r) { tr.append(h("td", { class: "num sep-left", text: "–" }), h("td", { class: "num", text: "–" })); continue; }
        row[m === "standard_limit" ? "standard" : "allowable"] = r.workability_percent;
        tr.append(
          h("td", { class: "num sep-left", "data-method": m, "data-value": r.workability_percent },
            h("span", { class: `wk-val${m === "standard_limit" ? " std" : ""}`, text: fmt(r.workability_percent) }),
            h("span", { class: `badge ${r.meets_target ? "ok" : "bad"}`, title: r.meets_target ? "" : t("wk.gap", { gap: fmt(r.gap_to_target_pp) }),
              text: r.meets_target ? t("wk.meets") : t("wk.misses") })),
          h("td", { class: "num", "data-downtime": m, "data-value": r.downtime_days_per_year, text: fmt(r.downtime_days_per_year) }));
      }
      bars.push(row);
    }
  }
  const warn = res.warnings && res.warnings.length
    ? h("div", { class: "banner warn" }, h("strong", { text: t("wk.warnings") }), h("ul", {}, ...res.warnings.map((w) => h("li", { text: typeof w === "string" ? w : JSON.stringify(w) }))))
    : null;
  const summary = h("section", { class: "panel" },
    h("div", { class: "panel-head" }, h("h2", { text: t("wk.title") }),
      h("span", { class: "muted", text: `${t("wk.target", { target })} · ${t("wk.total", { total: fmt(res.distribution_total_percent, 2), factor: fmt(res.normalisation_factor, 4) })}` })),
    tbl, warn);
  const chartEl = h("div", { class: "chart", id: "chart-wk" });
  // detail selection
  const d = S.detail;
  d.berth = S.study.berths.some((b) => b.name === d.berth) ? d.berth : S.study.berths[0].name;
  d.scenario = S.study.scenarios.some((s) => s.name === d.scenario) ? d.scenario : S.study.scenarios[0].name;
  d.method = d.method || "allowable_height";
  d.dir = S.study.wave_climate.directions.includes(d.dir) ? d.dir : S.study.wave_climate.directions[0];
  const sel = (id, label, value, options, key) => h("div", { class: "field" }, h("label", { for: id, text: label }),
    h("select", { id, onchange: (e) => { S.detail[key] = e.target.value; renderWorkabilityResults(); } },
      ...options.map(([v, l]) => h("option", { value: v, selected: v === value, text: l }))));
  const controls = h("div", { class: "controls" },
    sel("wk-berth", t("wk.pick_berth"), d.berth, S.study.berths.map((b) => [b.name, b.name]), "berth"),
    sel("wk-scenario", t("wk.pick_scenario"), d.scenario, S.study.scenarios.map((s) => [s.name, scLabel(s)]), "scenario"),
    sel("wk-method", t("wk.pick_method"), d.method, METHODS.map((m) => [m, t(`method.${m}`)]), "method"),
    sel("wk-dir", t("wk.pick_direction"), d.dir, S.study.wave_climate.directions.map((x) => [x, x]), "dir"));
  const std = resultFor(d.berth, d.scenario, "standard_limit"), al = resultFor(d.berth, d.scenario, "allowable_height");
  const dirs = S.study.wave_climate.directions;
  const dirTbl = h("table", { class: "data", id: "wk-dir-table" });
  const dh = dirTbl.createTHead().insertRow();
  [t("wk.direction"), t("wk.occurrence")].forEach((x, i) => dh.append(h("th", { class: i ? "num" : "", text: x })));
  METHODS.forEach((m) => dh.append(h("th", { class: "num", text: `${t(`method.${m}`)} (%)` })));
  const db = dirTbl.createTBody();
  if (std && al) {
    for (const x of dirs) {
      const tr = db.insertRow(); tr.dataset.dir = x;
      tr.append(h("th", { text: x }), h("td", { class: "num", text: fmt(std.by_direction[x].occurrence_percent, 2) }),
        h("td", { class: "num", text: fmt(std.by_direction[x].workability_within_direction_percent) }),
        h("td", { class: "num", text: fmt(al.by_direction[x].workability_within_direction_percent) }));
    }
  }
  const byDirChart = h("div", { class: "chart", id: "chart-bydir" });
  const distChart = h("div", { class: "chart tall", id: "chart-dist" });
  el.replaceChildren(summary,
    h("section", { class: "panel" }, chartEl),
    h("section", { class: "panel" }, h("div", { class: "panel-head" }, h("h2", { text: t("wk.detail") })), controls,
      h("div", { class: "two-col" }, h("div", {}, byDirChart, h("h3", { text: `${t("wk.by_dir_table")} — ${t("wk.within")}`, style: "margin:8px 0 4px" }), dirTbl), distChart)));
  if (bars.every((r) => r.standard !== undefined && r.allowable !== undefined)) charts.workabilityBars(chartEl, bars, target);
  const sc = scenarioByName(d.scenario);
  if (std && al) {
    charts.directionBars(byDirChart, dirs, std.by_direction, al.by_direction, t("wk.by_dir_title", { berth: d.berth, scenario: scLabel(sc) }));
    const info = res.berths[d.berth];
    const ratio = sc.wave_height_ratio[d.berth][d.dir];
    const nP = S.study.wave_climate.period_bins_s.length;
    const rat = (p) => (Array.isArray(ratio) ? ratio[p] : ratio);
    const limits = {
      standard_limit: [...Array(nP).keys()].map((p) => info.standard_limit_m / rat(p)),
      allowable_height: [...Array(nP).keys()].map((p) => (info.allowable_m_by_direction[d.dir][p] ?? 0) / rat(p)),
    };
    charts.workableDistribution(distChart, S.study.wave_climate, d.dir, limits, d.method,
      t("wk.dist_title", { dir: d.dir, berth: d.berth, scenario: scLabel(sc), method: t(`method.${d.method}`) }));
  }
}

// ---------------------------------------------------------------- wave climate tab --------

function dirShare(dir) {
  const g = S.study.wave_climate.joint_distribution_percent[dir];
  return g.flat().reduce((a, b) => a + b, 0);
}

function renderClimate(el) {
  const c = S.study.wave_climate;
  if (!c.directions.includes(S.dir)) S.dir = c.directions[0];
  const dir = S.dir;
  const total = c.directions.reduce((a, d) => a + dirShare(d), 0);
  const tol = (S.study.options && S.study.options.total_tolerance_percent) ?? 1.0;
  const dirTabs = h("div", { class: "dir-tabs", role: "tablist", "aria-label": t("clim.direction") },
    ...c.directions.map((d) => h("button", {
      type: "button", role: "tab", "aria-selected": d === dir ? "true" : "false", dataset: { dir: d },
      onclick: () => { S.dir = d; renderTab(); },
    }, h("span", { class: "d-name", text: d }), h("span", { class: "d-share", text: t("clim.share", { share: fmt(dirShare(d), 2) }) }),
      S.gridErrors[d] ? h("span", { class: "d-bad", text: `⚠ ${S.gridErrors[d]}` }) : null)));
  const info = h("div", { id: "clim-info", role: "status", "aria-live": "polite" });
  const errBox = h("div", { id: "clim-errors" });
  const gridHost = h("div", { class: "grid-wrap", id: "clim-grid" });
  const fileInput = h("input", { type: "file", id: "clim-file", accept: ".csv,.tsv,.txt,.xlsx,.xlsm,text/csv", "aria-label": t("clim.upload") });
  const upload = h("span", { class: "btn file-btn" }, t("clim.upload"), fileInput);
  const revert = h("button", { type: "button", class: "btn", id: "clim-revert", text: t("clim.revert"),
    onclick: () => {
      const saved = JSON.parse(S.saved).wave_climate.joint_distribution_percent[dir];
      if (saved) { S.study.wave_climate.joint_distribution_percent[dir] = clone(saved); }
      delete S.gridTexts[dir]; S.gridErrors[dir] = 0; touched(); renderTab();
    } });
  const totalLine = h("div", { id: "clim-total" });
  fillTotalLine(totalLine, total, tol);
  const heat = h("div", { class: "chart tall", id: "chart-heat" });
  el.append(
    h("section", { class: "panel" },
      h("div", { class: "panel-head" }, h("h2", { text: t("tabs.climate") }), h("div", { class: "btn-row", style: "margin:0" }, upload, revert,
        h("button", { type: "button", class: "btn", id: "clim-edit-bins", onclick: editDirectionsAndBins, text: t("clim.edit_bins") }))),
      dirTabs, h("p", { class: "hint", text: t("clim.paste_hint") }), info, gridHost, errBox, totalLine),
    h("section", { class: "panel" }, heat));

  const values = S.gridTexts[dir] ? null : c.joint_distribution_percent[dir];
  const shareBefore = () => dirShare(dir);
  const hl = hLabels(c), pl = pLabels(c);
  const grid = new EditableGrid(gridHost, values || c.joint_distribution_percent[dir], {
    rowLabels: hl, colLabels: pl, corner: t("clim.h_header"), unit: "%", totals: true,
    caption: t("clim.grid_caption", { dir }),
    onChange: (vals, nErr) => {
      S.gridTexts[dir] = grid.texts.map((r) => [...r]);
      S.gridErrors[dir] = nErr;
      showGridErrors(errBox, grid, hl, pl);
      if (vals) {
        S.study.wave_climate.joint_distribution_percent[dir] = vals;
        updateClimateSummary(dirTabs, totalLine, tol);
        drawHeat(heat, dir);
      } else updateClimateSummary(dirTabs, totalLine, tol);
      touched();
    },
    onPasteInfo: (msg, isErr, x) => showPasteInfo(info, msg, isErr, x, dir, grid, hl, pl, shareBefore),
  });
  if (S.gridTexts[dir]) { grid.setTexts(S.gridTexts[dir]); showGridErrors(errBox, grid, hl, pl); }
  fileInput.addEventListener("change", async () => {
    const f = fileInput.files[0];
    if (!f) return;
    try {
      const r = await api.parseTable(f, { rows: hl.length, cols: pl.length, sheet: dir });
      const shape = r.errors.find((e) => e.row === null);
      if (shape) {
        info.replaceChildren(h("p", { class: "banner error", role: "alert", id: "paste-error",
          text: t("err.upload_shape", { R: hl.length, C: pl.length, rows: r.rows, cols: r.cols }) }));
        return;
      }
      const bad = new Map(r.errors.map((e) => [`${e.row},${e.col}`, e.text]));
      const texts = r.values.map((row, i) => row.map((v, j) => (v === null ? bad.get(`${i},${j}`) ?? "" : String(v))));
      grid.setTexts(texts);
      const msg = t("clim.upload_ok", { rows: r.rows, cols: r.cols, file: f.name, sheet: r.sheet ? t("clim.upload_sheet", { sheet: r.sheet }) : "" })
        + (r.errors.length ? ` ${t("clim.errors_title", { n: r.errors.length })}` : "");
      // as a paste: the totals the server left out (and whether they match), the per-direction offer
      const sum = r.errors.length ? null : r.values.flat().reduce((a, b) => a + b, 0);
      showPasteInfo(info, msg, false, { rows: r.rows, cols: r.cols, bad: r.errors.length, whole: true, sum,
        totals: r.totals || null }, dir, grid, hl, pl, shareBefore);
      grid.emit();
    } catch (e) {
      info.replaceChildren(h("p", { class: "banner error", role: "alert", id: "paste-error", text: t("err.server", { msg: errorText(e) }) }));
    } finally { fileInput.value = ""; }
  });
  drawHeat(heat, dir);
}

/** "All directions: 101.30 % (must be 100 % ± 1 pp)", with Normalise to 100 % when it is off. */
function fillTotalLine(el, total, tol) {
  const off = Math.abs(total - 100) > tol;
  el.className = off ? "banner error total-line" : "muted total-line";
  el.replaceChildren(...[h("span", { text: t("clim.all_total", { total: fmt(total, 2), tol }) }), off && total > 0 ? " " : null,
    off && total > 0 ? normaliseButton(total) : null].filter(Boolean));
}

/** The banner after a paste: what was pasted, totals left out (and whether they match), per-direction tables. */
function showPasteInfo(box, msg, isErr, x, dir, grid, hl, pl, shareBefore) {
  if (isErr || !x) { box.replaceChildren(h("p", { class: `banner ${isErr ? "error" : "ok"}`, role: isErr ? "alert" : null, id: isErr ? "paste-error" : "paste-ok", text: msg })); return; }
  const parts = [h("p", { class: `banner ${x.bad ? "warn" : "ok"}`, id: "paste-ok", "data-bad": x.bad, text: msg })];
  const tot = x.totals || { mismatches: { row: [], col: [] } };
  const notes = [];
  if (tot.row !== null) notes.push(h("li", { "data-total": "row", text: t("clim.total_row", { label: tot.row || "Σ" }) }));
  if (tot.col !== null) notes.push(h("li", { "data-total": "col", text: t("clim.total_col", { label: tot.col || "Σ" }) }));
  const mm = (axis) => tot.mismatches[axis].map((m) => t("clim.total_mismatch_cell", {
    where: axis === "row" ? `${pl[m.index] ?? m.index + 1} s` : `${hl[m.index] ?? m.index + 1} m`, given: fmt(m.given, 2), sum: fmt(m.sum, 2) })).join("; ");
  const mismatch = [];
  if (tot.mismatches.row.length) mismatch.push(h("li", { "data-mismatch": "row", text: t("clim.total_mismatch", { what: t("clim.total_mismatch_what_row"), cells: mm("row") }) }));
  if (tot.mismatches.col.length) mismatch.push(h("li", { "data-mismatch": "col", text: t("clim.total_mismatch", { what: t("clim.total_mismatch_what_col"), cells: mm("col") }) }));
  if (notes.length) parts.push(h("ul", { class: "paste-notes", id: "paste-totals" }, ...notes));
  if (mismatch.length) parts.push(h("div", { class: "banner warn", id: "paste-total-mismatch", role: "alert" }, h("ul", {}, ...mismatch)));
  // a table within the direction (summing to 100 %) while the study has several directions: offer to scale it
  const c = S.study.wave_climate;
  const tol = (S.study.options && S.study.options.total_tolerance_percent) ?? 1.0;
  const before = shareBefore();
  if (x.whole && !x.bad && c.directions.length > 1 && Math.abs(x.sum - 100) <= tol) {
    const guess = before > 0 && Math.abs(before - 100) > tol ? before : 100 / c.directions.length;
    const inp = h("input", { type: "text", inputmode: "decimal", id: "per-dir-share", value: fmt(guess, 2), "aria-label": t("clim.per_dir_share", { dir }), style: "width:80px" });
    parts.push(h("div", { class: "banner info", id: "per-dir-offer" },
      h("span", { text: t("clim.per_dir", { sum: fmt(x.sum, 2) }) }), " ", withUnit(inp, "%"), " ",
      h("button", { type: "button", class: "btn small primary", id: "btn-scale-share", text: t("clim.scale"), onclick: () => {
        const share = parseCellText(inp.value, { allowEmpty: false });
        if (share.code || !(share.value > 0 && share.value <= 100)) { inp.classList.add("bad"); return; }
        const cur = dirShare(dir);
        const f = share.value / cur;
        c.joint_distribution_percent[dir] = c.joint_distribution_percent[dir].map((r) => r.map((v) => +(v * f).toPrecision(12)));
        delete S.gridTexts[dir];
        toast(t("clim.scaled", { dir, share: fmt(share.value, 2), f: fmt(f, 4) }));
        touched(); renderTab();
      } })));
  }
  box.replaceChildren(...parts);
}

function updateClimateSummary(dirTabs, totalLine, tol) {
  const c = S.study.wave_climate;
  dirTabs.querySelectorAll("button").forEach((b) => {
    const d = b.dataset.dir;
    b.querySelector(".d-share").textContent = t("clim.share", { share: fmt(dirShare(d), 2) });
    let bad = b.querySelector(".d-bad");
    if (S.gridErrors[d]) { if (!bad) { bad = h("span", { class: "d-bad" }); b.append(bad); } bad.textContent = `⚠ ${S.gridErrors[d]}`; }
    else if (bad) bad.remove();
  });
  const total = c.directions.reduce((a, d) => a + dirShare(d), 0);
  fillTotalLine(totalLine, total, tol);
}

/** Change the study's directions and bins (the working copy; Save stores it with PUT /ports/{id}/study). */
async function editDirectionsAndBins() {
  const c = S.study.wave_climate;
  const edgesOf = (bins) => [...bins.map((b) => b[0]), ...(bins[bins.length - 1][1] === null ? [] : [bins[bins.length - 1][1]])];
  const hOpen = c.height_bins_m[c.height_bins_m.length - 1][1] === null;
  const warn = h("ul", { class: "hint", id: "bins-warnings" });
  const parseList = (v) => v.split(/[,、\s]+/).map((x) => x.trim()).filter(Boolean);
  const plan = (form) => {
    const dirs = parseList($("#bins-dirs", form).value);
    const he = parseList($("#bins-h", form).value).map((x) => parseCellText(x, { allowEmpty: false }));
    const pe = parseList($("#bins-p", form).value).map((x) => parseCellText(x, { allowEmpty: false }));
    const inc = (a) => a.length >= 2 && a.every((x) => !x.code) && a.every((x, i) => i === 0 || x.value > a[i - 1].value);
    if (!dirs.length || new Set(dirs).size !== dirs.length || !(inc(he) || (he.length === 1 && !he[0].code)) || !inc(pe)) return null;
    const hv = he.map((x) => x.value), pv = pe.map((x) => x.value);
    const hb = hv.map((x, i) => [x, i + 1 < hv.length ? hv[i + 1] : null]);
    if (!hOpen && hv.length >= 2) hb.pop(); // the study's last bin was closed: keep the form (edges = n + 1)
    const pb = pv.slice(1).map((x, i) => [pv[i], x]);
    const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);
    return { dirs, hb, pb, binsChanged: !same(hb, c.height_bins_m) || !same(pb, c.period_bins_s),
      added: dirs.filter((d) => !c.directions.includes(d)), removed: c.directions.filter((d) => !dirs.includes(d)),
      periodCountChanged: pb.length !== c.period_bins_s.length };
  };
  const showPlan = (form) => {
    const x = plan(form);
    warn.replaceChildren(...(!x ? [h("li", { class: "bad-text", text: t("dlg.bins_err") })] : [
      x.binsChanged ? h("li", { text: t("dlg.bins_warn_bins") }) : null,
      x.added.length ? h("li", { text: t("dlg.bins_warn_new", { dirs: x.added.join(", ") }) }) : null,
      x.removed.length ? h("li", { text: t("dlg.bins_warn_removed", { dirs: x.removed.join(", ") }) }) : null,
      x.periodCountChanged ? h("li", { text: t("dlg.bins_warn_ratios") }) : null].filter(Boolean)));
  };
  const body = [
    textField("bins-dirs", t("dlg.bins_dirs"), c.directions.join(", ")),
    textField("bins-h", t("dlg.bins_h"), edgesOf(c.height_bins_m).join(", ")),
    textField("bins-p", t("dlg.bins_p"), edgesOf(c.period_bins_s).join(", ")),
    h("p", { class: "hint", text: t("dlg.bins_note") }), warn,
  ];
  const r = dialog({
    title: t("dlg.bins_title"), body,
    onOk: (form) => {
      const x = plan(form);
      if (!x) return t("dlg.bins_err");
      const first = c.directions[0];
      const zero = () => x.hb.map(() => x.pb.map(() => 0));
      const jd = Object.fromEntries(x.dirs.map((d) => [d, !x.binsChanged && c.joint_distribution_percent[d] ? c.joint_distribution_percent[d] : zero()]));
      for (const b of S.study.berths) {
        if (typeof b.wave_angle_deg === "object") {
          b.wave_angle_deg = Object.fromEntries(x.dirs.map((d) => [d, b.wave_angle_deg[d] ?? b.wave_angle_deg[first] ?? 45]));
        }
      }
      for (const sc of S.study.scenarios) {
        for (const bn of Object.keys(sc.wave_height_ratio)) {
          const old = sc.wave_height_ratio[bn];
          sc.wave_height_ratio[bn] = Object.fromEntries(x.dirs.map((d) => {
            let v = old[d] ?? 1.0;
            if (Array.isArray(v) && x.periodCountChanged) v = +(v.reduce((a, y) => a + y, 0) / v.length).toPrecision(6);
            return [d, v];
          }));
        }
      }
      S.study.wave_climate = { directions: x.dirs, height_bins_m: x.hb, period_bins_s: x.pb, joint_distribution_percent: jd };
      S.gridTexts = {}; S.gridErrors = {};
      [...S.formErrors.keys()].filter((k) => !k.startsWith("cs|")).forEach((k) => S.formErrors.delete(k));
      S.dir = x.dirs[0];
      touched(); renderTab();
      return null;
    },
  });
  const form = $("#dlg form");
  form.addEventListener("input", () => showPlan(form));
  showPlan(form);
  return r;
}

function showGridErrors(box, grid, hl, pl) {
  const errs = grid.errors();
  if (!errs.length) { box.replaceChildren(); return; }
  box.replaceChildren(h("div", { class: "banner error", role: "alert", id: "grid-errors" },
    h("strong", { text: t("clim.errors_title", { n: errs.length }) }),
    h("ul", { class: "err-list" }, ...errs.slice(0, 50).map((e) => h("li", {
      text: t("clim.cell_ref", { row: e.row + 1, col: e.col + 1, h: hl[e.row], p: pl[e.col], text: e.text, problem: t(`err.${e.code}`) }),
    })))));
}

let heatTimer = null;
function drawHeat(el, dir) {
  clearTimeout(heatTimer);
  heatTimer = setTimeout(() => {
    charts.distributionHeatmap(el, S.study.wave_climate, dir, t("clim.heatmap_title", { dir, share: fmt(dirShare(dir), 2) }));
  }, 120);
}

// ---------------------------------------------------------------- berths & scenarios tab --

function renderBerths(el) {
  const dirs = S.study.wave_climate.directions;
  const tbl = h("table", { class: "data", id: "berth-table" });
  const hr = tbl.createTHead().insertRow();
  [t("bs.name"), t("bs.ship"), t("bs.angle"), t("bs.source"), ""].forEach((x) => hr.append(h("th", { text: x })));
  const tb = tbl.createTBody();
  S.study.berths.forEach((b, i) => {
    const ang = anglesOf(b, dirs);
    const uniq = [...new Set(Object.values(ang))];
    const tr = tb.insertRow(); tr.dataset.berth = b.name;
    tr.append(h("th", { scope: "row", text: b.name }), h("td", { text: shipLabel(b) }),
      h("td", { class: "num", text: uniq.length === 1 ? `${uniq[0]}°` : dirs.map((d) => `${d} ${ang[d]}°`).join(", ") }),
      h("td", {}, t(`bs.src.${b.allowable_heights.source}`) + (b.allowable_heights.source === "published" && b.allowable_heights.published_errata === "corrected" ? ` (${t("bs.errata.corrected")})` : ""),
        isPreliminary(b.name) ? h("span", { class: "badge warn prelim", title: t("wk.preliminary_tip"), text: t("al.preview_badge") }) : null),
      h("td", { style: "text-align:right" },
        h("button", { type: "button", class: "btn small", "aria-label": `${t("bs.edit")} ${b.name}`, onclick: () => openEditor(i), text: t("bs.edit") }), " ",
        h("button", { type: "button", class: "btn small danger", disabled: S.study.berths.length < 2, "aria-label": `${t("bs.remove")} ${b.name}`,
          onclick: () => removeBerth(i), text: t("bs.remove") })));
  });
  el.append(h("section", { class: "panel" },
    h("div", { class: "panel-head" }, h("h2", { text: t("bs.berths") }),
      h("button", { type: "button", class: "btn primary small", id: "btn-add-berth", onclick: () => openEditor(-1), text: t("bs.add_berth") })),
    tbl, h("div", { id: "berth-editor" })));
  if (S.editor) renderEditor();
  el.append(renderScenarios());
}

async function removeBerth(i) {
  const b = S.study.berths[i];
  const r = await dialog({ title: t("bs.remove"), body: [h("p", { text: t("dlg.delete_berth_msg", { name: b.name }) })], okText: t("dlg.remove"), danger: true, onOk: () => null });
  if (r !== "ok") return;
  S.study.berths.splice(i, 1);
  S.study.scenarios.forEach((sc) => { delete sc.wave_height_ratio[b.name]; });
  [...S.formErrors.keys()].filter((k) => k.includes(`|${b.name}|`)).forEach((k) => S.formErrors.delete(k));
  S.editor = null;
  touched(); renderTab();
}

function openEditor(i) {
  const dirs = S.study.wave_climate.directions;
  const b = i >= 0 ? clone(S.study.berths[i]) : {
    name: `B${S.study.berths.length + 1}`, ship: { ship_type: "general_cargo", size: 10000 }, custom_ship: null,
    wave_angle_deg: 45, allowable_heights: { source: "published", published_errata: "as_printed" },
  };
  S.editor = { index: i, berth: b, angles: anglesOf(b, dirs), mode: b.custom_ship ? "custom" : "catalogue",
    baseType: b.ship ? b.ship.ship_type : "general_cargo", baseSize: b.ship ? b.ship.size : 10000 };
  renderEditor();
  setTimeout(() => $("#ed-name")?.focus(), 0);
}

function numInput(id, value, unit, { step = "any", min, max, onInput, label } = {}) {
  const inp = h("input", { id, type: "number", step, min, max, value: value ?? "", "aria-label": label || null, style: "width:90px" });
  if (onInput) inp.addEventListener("input", () => onInput(inp));
  return withUnit(inp, unit);
}

async function renderEditor() {
  const host = $("#berth-editor");
  if (!host || !S.editor) return;
  const E = S.editor, b = E.berth, dirs = S.study.wave_climate.directions;
  const err = h("div", { id: "ed-error" });
  const nameInp = h("input", { id: "ed-name", type: "text", value: b.name, required: true });
  const modeRow = h("div", { class: "radio-row", role: "radiogroup", "aria-label": t("bs.ship_source") },
    ...["catalogue", "custom"].map((m) => h("label", {}, h("input", { type: "radio", name: "ed-mode", value: m, checked: E.mode === m,
      onchange: () => { E.mode = m; if (m === "custom" && !b.custom_ship) initCustom(); renderEditor(); } }), t(`bs.${m}`))));
  const typeSel = h("select", { id: "ed-type", onchange: (e) => { E.baseType = e.target.value; E.baseSize = shipTypeInfo(E.baseType).sizes[0]; if (E.mode === "custom") initCustom(true); renderEditor(); } },
    ...S.shipTypes.map((st) => h("option", { value: st.key, selected: st.key === E.baseType, text: lang() === "ja" ? st.name_ja : st.name_en })));
  const st = shipTypeInfo(E.baseType);
  const sizeSel = h("select", { id: "ed-size", onchange: (e) => { E.baseSize = Number(e.target.value); if (E.mode === "custom") initCustom(true); renderEditor(); } },
    ...(st ? st.sizes : []).map((s) => h("option", { value: s, selected: s === E.baseSize, text: fmtSize(s) })));
  const errataSel = h("select", { id: "ed-errata", onchange: (e) => { b.allowable_heights.published_errata = e.target.value; } },
    ...["as_printed", "corrected"].map((x) => h("option", { value: x, selected: (b.allowable_heights.published_errata || "as_printed") === x, text: t(`bs.errata.${x}`) })));
  const angleInputs = dirs.map((d) => h("div", { class: "field" }, h("label", { for: `ed-angle-${d}`, text: d }),
    numInput(`ed-angle-${d}`, E.angles[d], "°", { min: 0, max: 90, step: "any", onInput: (inp) => { E.angles[d] = inp.value === "" ? NaN : Number(inp.value); inp.classList.toggle("bad", !(E.angles[d] >= 0 && E.angles[d] <= 90)); } })));
  const props = h("div", { id: "ed-particulars" }, h("p", { class: "muted", text: t("app.loading") }));
  const form = h("form", { class: "panel editor", id: "berth-form", "aria-labelledby": "ed-title", onsubmit: (e) => { e.preventDefault(); applyEditor(); } },
    h("h3", { id: "ed-title", text: E.index >= 0 ? t("bs.editor_edit", { name: S.study.berths[E.index].name }) : t("bs.editor_new") }),
    h("div", { class: "form-row" },
      h("div", { class: "field" }, h("label", { for: "ed-name", text: t("bs.name") }), nameInp),
      h("div", { class: "field" }, h("span", { class: "lbl", text: t("bs.ship_source") }), modeRow),
      h("div", { class: "field" }, h("label", { for: "ed-type", text: E.mode === "custom" ? `${t("bs.base_ship")}: ${t("bs.ship_type")}` : t("bs.ship_type") }), typeSel),
      h("div", { class: "field" }, h("label", { for: "ed-size", text: `${t("bs.size")} (${st ? st.size_unit : "DWT"})` }), sizeSel),
      E.mode === "catalogue" ? h("div", { class: "field" }, h("label", { for: "ed-errata", text: t("bs.errata") }), errataSel) : null),
    h("fieldset", {}, h("legend", { text: t("bs.angles_title") }), h("div", { class: "form-row", style: "margin:0" }, ...angleInputs)),
    props, E.index < 0 ? h("p", { class: "hint", text: t("bs.new_berth_ratios") }) : null, err,
    h("div", { class: "btn-row" },
      h("button", { type: "submit", class: "btn primary", id: "ed-apply", text: t("bs.apply") }),
      h("button", { type: "button", class: "btn", onclick: () => { S.editor = null; host.replaceChildren(); }, text: t("bs.cancel") })));
  nameInp.addEventListener("input", () => { b.name = nameInp.value; });
  host.replaceChildren(form);
  // particulars of the (base) catalogue ship, or the custom ship's editable fields
  try {
    const cs = await shipCase(E.baseType, E.baseSize);
    if (S.editor !== E) return;
    if (E.mode === "catalogue") props.replaceChildren(particulars(cs.ship, cs.rope_material_of_text));
    else props.replaceChildren(customFields(E));
  } catch (e) { props.replaceChildren(h("p", { class: "banner error", text: errorText(e) })); }
}

const PARTICULARS = [
  ["L_oa_m", "m", 1], ["L_pp_m", "m", 1], ["B_m", "m", 1], ["D_m", "m", 1], ["draft_m", "m", 2], ["displacement_t", "t", 0],
  ["Cb", "–", 2], ["GM_m", "m", 2], ["KG_m", "m", 2], ["roll_period_s", "s", 1], ["water_depth_m", "m", 1], ["quay_reflection", "–", 2],
  ["standard_limit_m", "m", 2],
];
const FENDER = [["height_mm", "mm", 0], ["allowable_deflection_m", "m", 3], ["berthing_energy_tf_m", "tf·m", 2], ["absorbed_energy_tf_m", "tf·m", 2]];
const MOORING = [["diameter_mm", "mm", 0], ["breaking_load_tf", "tf", 1], ["initial_tension_tf", "tf", 2], ["lines", "", 0]];

function particulars(ship, ropeOfText = null) {
  const row = (key, v, unit) => h("div", {}, h("dt", { text: t(key) }), h("dd", { text: `${v}${unit && unit !== "–" ? ` ${unit}` : ""}` }));
  return h("div", { class: "props-cols", id: "ship-props" },
    h("div", {}, h("h4", { text: t("bs.particulars") }), h("dl", { class: "props" },
      row("ship.size_class", t(`size_class.${ship.size_class}`), ""),
      ...PARTICULARS.map(([k, u, dg]) => row(`ship.${k}`, ship[k] === null || ship[k] === undefined ? "–" : Number(ship[k]).toFixed(dg), u)))),
    h("div", {}, h("h4", { text: t("bs.fender") }), h("dl", { class: "props" },
      ...FENDER.map(([k, u, dg]) => row(`ship.fender.${k}`, Number(ship.fender[k]).toFixed(dg), u)))),
    h("div", {}, h("h4", { text: t("bs.mooring") }), h("dl", { class: "props" },
      // the rope computed tables take, where the note's text corrects Table B.2 (docs/decisions.md)
      row("ship.mooring.material", ropeOfText ? `${t(`rope.${ropeOfText}`)} *` : t(`rope.${ship.mooring.material}`), ""),
      ...MOORING.map(([k, u, dg]) => row(`ship.mooring.${k}`, Number(ship.mooring[k]).toFixed(dg), u))),
      ropeOfText ? h("p", { class: "hint", id: "rope-of-text",
        text: t("bs.rope_of_text", { used: t(`rope.${ropeOfText}`), printed: t(`rope.${ship.mooring.material}`) }) }) : null));
}

async function initCustom(rebase = false) {
  const E = S.editor;
  const cs = await shipCase(E.baseType, E.baseSize);
  const tbl = await publishedTable(E.baseType, E.baseSize, "as_printed");
  if (!E.berth.custom_ship || rebase) {
    const name = E.berth.custom_ship ? E.berth.custom_ship.name : `${shipTypeName(E.baseType)} ${fmtSize(E.baseSize)} (custom)`;
    E.berth.custom_ship = { ...clone(cs.ship), name };
  }
  if (E.berth.allowable_heights.source !== "user" || !E.berth.allowable_heights.table || rebase) {
    E.berth.allowable_heights = { source: "user", table: { periods_s: tbl.periods_s, angles_deg: tbl.angles_deg, heights_m: clone(tbl.heights_m) } };
  }
  renderEditor();
}

function customFields(E) {
  const cs = E.berth.custom_ship;
  if (!cs) { initCustom(); return h("p", { class: "muted", text: t("app.loading") }); }
  const field = (path, unit, labelKey) => {
    const [a, b2] = path.split(".");
    const obj = b2 ? cs[a] : cs;
    const key = b2 || a;
    const id = `cs-${path.replace(".", "-")}`;
    return h("div", { class: "field" }, h("label", { for: id, text: t(labelKey || `ship.${path}`) }),
      numInput(id, obj[key], unit, { onInput: (inp) => {
        const v = Number(inp.value);
        const ok = inp.value !== "" && Number.isFinite(v) && v > 0;
        inp.classList.toggle("bad", !ok);
        if (ok) obj[key] = key === "lines" ? Math.round(v) : v;
        if (ok) S.formErrors.delete(`cs|${path}|`); else S.formErrors.set(`cs|${path}|`, null);
      } }));
  };
  const nameInp = h("input", { id: "cs-name", type: "text", value: cs.name, oninput: (e) => { cs.name = e.target.value; } });
  const sizeClass = h("select", { id: "cs-size-class", onchange: (e) => { cs.size_class = e.target.value; } },
    ...["small", "medium_large", "very_large"].map((k) => h("option", { value: k, selected: cs.size_class === k, text: t(`size_class.${k}`) })));
  const tbl = E.berth.allowable_heights.table;
  const gridHost = h("div", { class: "grid-wrap" });
  const grid = new EditableGrid(gridHost, tbl.heights_m, {
    rowLabels: tbl.angles_deg.map((a) => `${a}°`), colLabels: tbl.periods_s.map((p) => `${p} s`), corner: t("al.angle_col"), unit: "m",
    allowEmpty: true, emptyValue: null, caption: t("bs.custom_table"),
    onChange: (vals, n) => { if (vals) tbl.heights_m = vals; if (n) S.formErrors.set("cs|table|", null); else S.formErrors.delete("cs|table|"); },
  });
  gridHost.querySelector("table").classList.add("wide");
  return h("div", { id: "custom-ship" },
    h("div", { class: "form-row" },
      h("div", { class: "field" }, h("label", { for: "cs-name", text: t("bs.custom_name") }), nameInp),
      h("div", { class: "field" }, h("label", { for: "cs-size-class", text: t("ship.size_class") }), sizeClass)),
    h("fieldset", {}, h("legend", { text: t("bs.particulars") }), h("div", { class: "form-grid" },
      ...["L_oa_m", "L_pp_m", "B_m", "D_m", "draft_m"].map((k) => field(k, "m")), field("displacement_t", "t"),
      field("GM_m", "m"), field("KG_m", "m"), field("roll_period_s", "s"), field("water_depth_m", "m"), field("standard_limit_m", "m"))),
    h("fieldset", {}, h("legend", { text: `${t("bs.fender")} / ${t("bs.mooring")}` }), h("div", { class: "form-grid" },
      field("fender.height_mm", "mm"), field("fender.allowable_deflection_m", "m"), field("mooring.diameter_mm", "mm"),
      field("mooring.breaking_load_tf", "tf"), field("mooring.lines", "–"))),
    gridHost);
}

function applyEditor() {
  const E = S.editor, b = E.berth, dirs = S.study.wave_climate.directions;
  const err = $("#ed-error");
  const fail = (msg) => { err.replaceChildren(h("p", { class: "banner error", role: "alert", text: msg })); };
  const name = (b.name || "").trim();
  if (!name) return fail(t("dlg.name_required"));
  const oldName = E.index >= 0 ? S.study.berths[E.index].name : null;
  if (S.study.berths.some((x, i) => x.name === name && i !== E.index)) return fail(t("err.duplicate_berth"));
  if (dirs.some((d) => !(E.angles[d] >= 0 && E.angles[d] <= 90))) return fail(t("err.angle"));
  if ([...S.formErrors.keys()].some((k) => k.startsWith("cs|"))) { if (E.mode === "custom") return fail(t("err.positive")); }
  const vals = [...new Set(dirs.map((d) => E.angles[d]))];
  const out = { name, wave_angle_deg: vals.length === 1 ? vals[0] : { ...E.angles } };
  if (E.mode === "catalogue") {
    out.ship = { ship_type: E.baseType, size: E.baseSize };
    out.custom_ship = null;
    const prev = b.allowable_heights;
    out.allowable_heights = prev.source === "published" || prev.source === "user"
      ? { source: "published", published_errata: prev.published_errata || "as_printed" } : prev;
    if (prev.source === "computed" && E.index >= 0) {
      const old = S.study.berths[E.index].ship;
      if (!old || old.ship_type !== E.baseType || old.size !== E.baseSize) out.allowable_heights = { source: "published", published_errata: "as_printed" };
    }
  } else {
    out.ship = null;
    out.custom_ship = b.custom_ship;
    out.allowable_heights = b.allowable_heights;
  }
  [...S.formErrors.keys()].filter((k) => k.startsWith("cs|")).forEach((k) => S.formErrors.delete(k));
  if (E.index >= 0) {
    S.study.berths[E.index] = out;
    if (oldName !== name) S.study.scenarios.forEach((sc) => { sc.wave_height_ratio[name] = sc.wave_height_ratio[oldName]; delete sc.wave_height_ratio[oldName]; });
  } else {
    S.study.berths.push(out);
    S.study.scenarios.forEach((sc) => { sc.wave_height_ratio[name] = Object.fromEntries(dirs.map((d) => [d, 1.0])); });
  }
  S.editor = null;
  touched(); renderTab();
}

/** A ratio cell's text -> {value} or {error: {code, n}} (one ratio, or one per period bin). */
function parseRatio(text) {
  const parts = String(text).normalize("NFKC").trim().split(/[\s;]+/).filter(Boolean);
  const nb = S.study.wave_climate.period_bins_s.length;
  const vals = parts.map((x) => parseCellText(x, { allowEmpty: false }));
  const bad = vals.find((v) => v.code);
  if (!parts.length) return { error: { code: "ratio" } };
  if (bad) return { error: { code: bad.code === "decimal_comma" ? "decimal_comma" : "ratio" } };
  const nums = vals.map((v) => v.value);
  if (nums.some((x) => !(x > 0 && x <= 10))) return { error: { code: "ratio" } };
  if (nums.length !== 1 && nums.length !== nb) return { error: { code: "ratio_count", n: nums.length, nb } };
  return { value: nums.length === 1 ? nums[0] : nums };
}
function ratioProblem(err) { return err.code === "ratio_count" ? t("err.ratio_count", { n: err.n, nb: err.nb }) : t(`err.${err.code}`); }

function renderScenarios() {
  const dirs = S.study.wave_climate.directions;
  const sec = h("section", { class: "panel", id: "scenarios" },
    h("div", { class: "panel-head" }, h("h2", { text: t("bs.scenarios") }),
      h("button", { type: "button", class: "btn primary small", id: "btn-add-scenario", onclick: addScenario, text: t("bs.add_scenario") })),
    h("p", { class: "hint", text: t("bs.ratio_hint") }));
  const wrap = h("div", { class: "two-col" });
  S.study.scenarios.forEach((sc, si) => {
    // the label as shown (Port A's default labels translated); the scenario's key stays internal
    const labelInp = h("input", { type: "text", class: "inline-input", value: scLabel(sc), id: `sc-label-${si}`, dataset: { scenario: sc.name },
      oninput: (e) => { sc.label = e.target.value || null; touched(); } });
    const tbl = h("table", { class: "grid ratio", dataset: { scenario: sc.name } });
    const hr = tbl.createTHead().insertRow();
    hr.append(h("th", { class: "corner", text: `${t("wk.berth")} \\ ${t("wk.direction")}` }));
    dirs.forEach((d) => hr.append(h("th", { scope: "col", text: `${d} (–)` })));
    const tb = tbl.createTBody();
    const errBox = h("div", { class: "ratio-errors", dataset: { scenario: sc.name } });
    const showErrors = () => {
      const errs = [...S.formErrors.entries()].filter(([k, v]) => v && v.scenario === sc.name);
      errBox.replaceChildren(...(errs.length ? [h("div", { class: "banner error", role: "alert" },
        h("strong", { text: t("err.ratio_title", { n: errs.length }) }),
        h("ul", { class: "err-list" }, ...errs.map(([, v]) => h("li", { text: t("err.ratio_ref", {
          scenario: scLabel(sc), berth: v.berth, dir: v.dir, text: v.text, problem: ratioProblem(v.error) }) }))))] : []));
    };
    for (const b of S.study.berths) {
      const tr = tb.insertRow();
      tr.append(h("th", { scope: "row", text: b.name }));
      dirs.forEach((d) => {
        const v = sc.wave_height_ratio[b.name][d];
        const key = `${sc.name}|${b.name}|${d}`;
        const pending = S.formErrors.get(key);
        const perPeriod = Array.isArray(v);
        const inp = h("input", { type: "text", inputmode: "decimal", value: pending ? pending.text : perPeriod ? v.join(" ") : String(v), autocomplete: "off",
          "aria-label": `${scLabel(sc)}, ${b.name}, ${d}: ${t("bs.scenarios")}`, dataset: { scenario: sc.name, berth: b.name, dir: d },
          title: pending ? ratioProblem(pending.error) : perPeriod ? t("bs.per_period") : "" });
        inp.addEventListener("input", () => {
          const r = parseRatio(inp.value);
          const ok = !r.error;
          inp.classList.toggle("bad", !ok);
          inp.title = ok ? (Array.isArray(r.value) ? t("bs.per_period") : "") : ratioProblem(r.error);
          inp.setAttribute("aria-invalid", ok ? "false" : "true");
          if (ok) { sc.wave_height_ratio[b.name][d] = r.value; S.formErrors.delete(key); }
          else S.formErrors.set(key, { scenario: sc.name, berth: b.name, dir: d, text: inp.value, error: r.error });
          showErrors();
          touched();
        });
        inp.addEventListener("focus", () => inp.select());
        if (pending) { inp.classList.add("bad"); inp.setAttribute("aria-invalid", "true"); }
        tr.insertCell().append(inp);
      });
    }
    showErrors();
    wrap.append(h("div", { class: "scenario-block", dataset: { scenario: sc.name } },
      h("div", { class: "sc-head" },
        h("label", { for: `sc-label-${si}`, class: "sc-key", text: t("bs.scenario_label") }), labelInp,
        h("button", { type: "button", class: "btn small danger", disabled: S.study.scenarios.length < 2, onclick: () => removeScenario(si), text: t("bs.remove_scenario") })),
      h("div", { class: "grid-wrap" }, tbl), errBox));
  });
  sec.append(wrap);
  return sec;
}

async function addScenario() {
  await dialog({
    title: t("bs.add_scenario"),
    body: [textField("sc-new-name", t("bs.new_scenario_name"), `scenario_${S.study.scenarios.length + 1}`),
      h("div", { class: "field" }, h("label", { for: "sc-new-label", text: t("bs.new_scenario_label") }), h("input", { id: "sc-new-label", type: "text", value: "" })),
      h("div", { class: "field" }, h("label", { for: "sc-copy", text: t("bs.copy_from") }),
        h("select", { id: "sc-copy" }, ...S.study.scenarios.map((s) => h("option", { value: s.name, text: scLabel(s) }))))],
    onOk: (form) => {
      const name = $("#sc-new-name", form).value.trim();
      if (!name) return t("dlg.name_required");
      if (S.study.scenarios.some((s) => s.name === name)) return t("err.duplicate_scenario");
      const from = scenarioByName($("#sc-copy", form).value);
      S.study.scenarios.push({ name, label: $("#sc-new-label", form).value.trim() || null, wave_height_ratio: clone(from.wave_height_ratio) });
      touched(); renderTab();
      return null;
    },
  });
}

async function removeScenario(i) {
  const sc = S.study.scenarios[i];
  const r = await dialog({ title: t("bs.remove_scenario"), body: [h("p", { text: t("dlg.delete_scenario_msg", { name: scLabel(sc) }) })], okText: t("dlg.remove"), danger: true, onOk: () => null });
  if (r !== "ok") return;
  S.study.scenarios.splice(i, 1);
  [...S.formErrors.keys()].filter((k) => k.startsWith(`${sc.name}|`)).forEach((k) => S.formErrors.delete(k));
  touched(); renderTab();
}

// ---------------------------------------------------------------- allowable heights tab ---

function renderAllowable(el) {
  const berths = S.study.berths;
  if (!berths.some((b) => b.name === S.alBerth)) S.alBerth = berths[0].name;
  const b = berths.find((x) => x.name === S.alBerth);
  const dirs = S.study.wave_climate.directions;
  if (!b.ship) S.alSource = "user";
  else if (S.alSource === "user") S.alSource = b.allowable_heights.source === "computed" ? "computed" : "published";
  const berthSel = h("select", { id: "al-berth", onchange: (e) => { S.alBerth = e.target.value; S.alSource = "published"; renderTab(); } },
    ...berths.map((x) => h("option", { value: x.name, selected: x.name === b.name, text: `${x.name} — ${shipLabel(x)}` })));
  const srcRow = h("div", { class: "radio-row", role: "radiogroup", "aria-label": t("al.source"), id: "al-source" },
    ...["published", "computed"].map((s) => h("label", {}, h("input", { type: "radio", name: "al-src", value: s, checked: S.alSource === s, disabled: !b.ship,
      onchange: () => { S.alSource = s; renderTab(); } }), t(`al.${s}`))));
  const chart = h("div", { class: "chart tall", id: "chart-allow" });
  const tableHost = h("div", { id: "al-table" });
  const extra = h("div", { id: "al-extra" });
  const more = h("div", { id: "al-computed-more" }); // computed tables: governing, regressions, comparison
  const angles = [...new Set(Object.values(anglesOf(b, dirs)))];
  el.append(h("section", { class: "panel" },
    h("div", { class: "controls" },
      h("div", { class: "field" }, h("label", { for: "al-berth", text: t("al.berth") }), berthSel),
      h("div", { class: "field" }, h("span", { class: "lbl", text: t("al.source") }), srcRow)),
    !b.ship ? h("p", { class: "banner info", text: t("al.custom_table") }) : null,
    h("p", { class: "hint", text: t("al.berth_angles", { angles: angles.map((a) => `${a}°`).join(", ") }) }),
    chart, extra),
  h("section", { class: "panel" }, h("h3", { text: t("al.table_title") }), tableHost), more);
  const stdLimit = b.ship ? null : b.custom_ship.standard_limit_m;
  const usedAngles = (tbl) => angles.map((a) => {
    const opts = tbl.angles_deg.filter((x) => x >= a);
    return opts.length ? Math.min(...opts) : a;
  });
  const show = (tbl, limit, title, overlays = []) => {
    charts.allowableLines(chart, tbl, limit, usedAngles(tbl), title, overlays);
    tableHost.replaceChildren(tableView(tbl));
  };
  if (!b.ship) {
    show(b.allowable_heights.table, stdLimit, t("al.chart_title", { ship: shipLabel(b) }));
    return;
  }
  const title = t("al.chart_title", { ship: shipLabel(b) });
  shipCase(b.ship.ship_type, b.ship.size).then(async (cs) => {
    const limit = cs.ship.standard_limit_m;
    if (S.alSource === "published") {
      const errata = b.allowable_heights.published_errata || "as_printed";
      const tbl = await publishedTable(b.ship.ship_type, b.ship.size, errata);
      if (!chart.isConnected) return;
      show(tbl, limit, `${title} (${t("al.published")})`);
      extra.replaceChildren(h("p", { class: "hint", text: tbl.errata.length
        ? t("al.errata", { list: tbl.errata.map((x) => (typeof x === "string" ? x : [x.angle_deg ?? x.angle, x.period_s ?? x.period, x.printed ?? x.value].filter((v) => v !== undefined).join(" / ") || JSON.stringify(x))).join("; ") })
        : t("al.no_errata") }));
    } else {
      renderComputed(b, cs, limit, title, chart, tableHost, extra, show, more, usedAngles);
    }
  }).catch((e) => extra.replaceChildren(h("p", { class: "banner error", text: errorText(e) })));
}

function tableView(tbl) {
  const t2 = h("table", { class: "data", id: "al-values", style: "width:auto" });
  const hr = t2.createTHead().insertRow();
  hr.append(h("th", { text: t("al.angle_col") }));
  tbl.periods_s.forEach((p) => hr.append(h("th", { class: "num", text: `${p} s` })));
  const tb = t2.createTBody();
  tbl.angles_deg.forEach((a, i) => {
    const tr = tb.insertRow();
    tr.append(h("th", { text: `${a}°` }));
    tbl.heights_m[i].forEach((v) => tr.append(h("td", { class: "num", text: v === null ? "–" : `${fmt(v, 2)} m` })));
  });
  return t2;
}

async function renderComputed(b, cs, limit, title, chart, tableHost, extra, show, more, usedAngles) {
  const box = h("div", { class: "job-area", id: "job-area" });
  extra.replaceChildren(box);
  let tables = [];
  try {
    tables = (await api.tables("computed")).filter((x) => x.case_type === b.ship.ship_type && Number(x.size) === Number(b.ship.size));
  } catch (e) { /* the list endpoint exists; an error is shown below */ box.append(h("p", { class: "banner error", text: errorText(e) })); }
  if (!chart.isConnected) return;
  const inUse = b.allowable_heights.source === "computed" ? b.allowable_heights.table_id : null;
  const cur = computed.shownTable(b.ship, tables, inUse);
  tables.forEach((x) => S.computedTables.set(x.id, x));
  if (cur) {
    const curTitle = `${title} (${t("al.computed")})${computed.isQuick(cur) ? ` — ${t("al.preview_badge")}` : ""}`;
    // the chart with the tables ticked for overlay (the ship under other wind and loading, TN-779 Fig. 7)
    const redraw = () => show(cur, limit, curTitle, computed.overlaid(tables, cur.id).map((x) => ({
      table: { angles_deg: x.angles_deg, periods_s: x.periods_s, heights_m: x.heights_m }, label: computed.conditionsText(x) })));
    redraw();
    const ov = computed.overlaySelector(tables, cur.id, redraw);
    if (ov) box.append(ov);
    box.append(computed.tableList(tables, cur.id, inUse, {
      onShow: (x) => { computed.show(b.ship, x.id); renderTab(); },
      onUse: async (x) => {
        if (computed.isQuick(x)) {
          const r = await dialog({ title: t("al.preview_title", { berth: b.name }),
            body: [h("p", { id: "preview-confirm-msg", text: t("al.preview_msg", { name: computed.tableTitle(x), what: computed.describe(x) }) })],
            okText: t("al.preview_ok"), onOk: () => null });
          if (r !== "ok") return;
        }
        b.allowable_heights = { source: "computed", table_id: x.id }; computed.show(b.ship, x.id); touched(); renderTab();
      },
    }));
    computed.renderDetail(more, cur, { berthAngles: usedAngles(cur), errata: b.allowable_heights.published_errata || "as_printed" });
  } else {
    if (window.Plotly) window.Plotly.purge(chart);
    chart.replaceChildren(); chart.removeAttribute("data-rendered"); chart.hidden = true;
    tableHost.replaceChildren(h("p", { class: "muted", text: t("al.no_computed") }));
    box.append(h("p", { class: "banner info", id: "no-computed", text: t("al.no_computed") }));
  }
  const key = `${b.ship.ship_type}/${b.ship.size}`;
  const status = h("div", { id: "job-status", role: "status", "aria-live": "polite", dataset: { shipKey: key } });
  const btn = h("button", { type: "button", class: "btn primary", id: "btn-compute", text: t("al.compute"),
    onclick: () => startJob(b, cs, status, btn) });
  box.append(computed.modeSelector(), computed.conditionsSelector(),
    h("div", { class: "form-row", style: "align-items:center;margin:0" }, btn, h("span", { class: "hint", text: t("al.compute_hint") })), status);
  if (S.job && S.job.key === key) { drawJob(status); btn.disabled = true; return; }
  if (!S.job) {
    // a job of this ship still running on the server (e.g. after a reload): follow it again
    const j = await computed.activeJobFor(b.ship);
    if (j && status.isConnected && !S.job) {
      S.job = { id: j.id, key, ship: { ship_type: b.ship.ship_type, size: b.ship.size }, data: j, started: performance.now() };
      btn.disabled = true;
      drawJob(status);
      pollJob(status, btn);
    }
  }
}

async function startJob(b, cs, status, btn) {
  btn.disabled = true;
  try {
    // POST /allowable/jobs: 200 {cached: true, table_id} when the table is stored already,
    // 202 {job: {id, status, cases_done, cases_total, eta_s, ...}} when a job computes it.
    // The settings: quick preview (small grid, coarse mesh, short records) or the note's defaults.
    const res = await api.startAllowableJob(computed.jobBody(b.ship));
    if (res.status === 404 || res.status === 405 || res.status === 501) {
      status.replaceChildren(h("p", { class: "banner warn", id: "job-unavailable", text: t("al.not_available", { status: res.status }) }));
      btn.disabled = false;
      return;
    }
    const body = await res.json().catch(() => ({}));
    if (!res.ok) throw new ApiError(res.status, body);
    if (body.cached || (!body.job && body.table_id)) {
      if (body.table_id) computed.show(b.ship, body.table_id);
      toast(t("al.job_done")); if (S.tab === "allowable") renderTab(); return;
    }
    const job = body.job || body;
    S.job = { id: job.id, key: `${b.ship.ship_type}/${b.ship.size}`, ship: { ship_type: b.ship.ship_type, size: b.ship.size }, data: job, started: performance.now() };
    drawJob(status);
    pollJob(status, btn);
  } catch (e) {
    status.replaceChildren(h("p", { class: "banner error", id: "job-error", text: t("al.job_failed", { msg: errorText(e) }) }));
    btn.disabled = false;
  }
}

function jobProgress(j) {
  const p = typeof j.progress === "object" && j.progress ? j.progress : {};
  return {
    done: j.cases_done ?? p.done ?? 0, total: j.cases_total ?? p.total ?? null, left: j.eta_s ?? p.eta_s ?? null,
    state: j.status ?? "running",
    // the job's phase (docs/jobs.md): "hydrodynamics" (progress by BEM frequency) then "simulating" (by case)
    phase: j.phase ?? null, pDone: j.phase_done ?? null, pTotal: j.phase_total ?? null, phaseLeft: j.phase_eta_s ?? null,
  };
}

/** The progress line; elapsed and time left tick between polls (the server's figures + the time since). */
function jobLabel(j) {
  const x = jobProgress(j.data);
  if (j.cancelling && x.state === "running") return t("al.cancelling");
  if (x.state === "queued") return t("al.queued");
  const running = x.state === "running";
  const dt = running && j.receivedAt ? (performance.now() - j.receivedAt) / 1000 : 0;
  const tick = (v) => (v === null || v === undefined ? null : Math.max(0, v - dt));
  const leftText = (v, unknownKey) => (v === null ? (unknownKey ? t(unknownKey) : null) : v > 0 ? t("al.left", { t: fmtDuration(v) }) : t("al.finishing"));
  const parts = [];
  if (x.phase === "hydrodynamics") {
    parts.push(x.pTotal ? t("al.progress_hydro", { done: x.pDone ?? 0, total: x.pTotal }) : t("al.progress_hydro_start"));
    parts.push(leftText(tick(x.phaseLeft), "al.left_unknown_hydro"));
  } else if (x.phase === "simulating") {
    parts.push(t("al.progress_sim", { done: x.done, total: x.total ?? "?" }));
    parts.push(leftText(tick(x.left), "al.left_unknown_sim"));
  } else {
    const l = tick(x.left);
    parts.push(l !== null ? t("al.progress", { done: x.done, total: x.total ?? "?", left: fmtDuration(l) }) : t("al.progress_unknown", { done: x.done, total: x.total ?? "?" }));
  }
  const el = j.data.elapsed_s;
  if (el !== null && el !== undefined) parts.push(t("al.elapsed", { t: fmtDuration(el + dt) }));
  return parts.filter(Boolean).join(" · ");
}

function drawJob(status) {
  const j = S.job;
  if (!j) return;
  const x = jobProgress(j.data);
  const inHydro = x.phase === "hydrodynamics";
  const done = inHydro ? (x.pDone ?? 0) : x.done, total = inHydro ? x.pTotal : x.total;
  const frac = total ? done / total : 0;
  const busy = x.state === "running" && !done;
  const steps = x.phase ? h("ol", { class: "job-steps", id: "job-steps" }, ...["hydrodynamics", "simulating"].map((ph, k) => h("li", {
    class: ph === x.phase ? "current" : (x.phase === "simulating" && k === 0 ? "done" : ""), dataset: { phase: ph }, text: t(`al.phase.${ph}`) }))) : null;
  status.replaceChildren(...[
    steps,
    h("div", { class: "form-row", style: "align-items:center;margin:0" },
      h("div", { class: `progress${busy ? " busy" : ""}`, role: "progressbar", "aria-valuemin": 0, "aria-valuemax": total || 100, "aria-valuenow": done,
        "aria-label": x.phase ? t(`al.phase.${x.phase}`) : t("al.compute"), dataset: { phase: x.phase || "" } },
        h("div", { style: `width:${(frac * 100).toFixed(1)}%` })),
      h("button", { type: "button", class: "btn small", id: "btn-job-cancel", disabled: !!j.cancelling, text: t("al.cancel_job"), onclick: async () => {
        j.cancelling = true;
        drawJob(status);
        try { await fetch(`/api/v1/jobs/${j.id}/cancel`, { method: "POST" }); } catch (_) { /* shown by the next poll */ }
      } })),
    h("span", { class: "hint", id: "job-progress", text: jobLabel(j) }),
    busy && !x.phase ? h("p", { class: "hint", id: "job-first", text: t("al.progress_first") }) : null].filter(Boolean));
}

async function pollJob(status0, btn0) {
  const j = S.job;
  j.receivedAt = j.receivedAt ?? performance.now();
  // the view may be re-rendered meanwhile (language, tab, berth): use the current status element of this ship
  const status = () => { const el = document.getElementById("job-status"); return el && el.dataset.shipKey === j.key ? el : (status0.isConnected ? status0 : null); };
  const release = () => { const b = document.getElementById("btn-compute"); if (b) b.disabled = false; btn0.disabled = false; };
  // elapsed and time left move every second, also while the server is slow to answer (e.g. busy building the database)
  const ticker = setInterval(() => {
    if (S.job !== j) { clearInterval(ticker); return; }
    const el = status()?.querySelector("#job-progress");
    if (el) el.textContent = jobLabel(j);
  }, 1000);
  try {
    while (S.job === j) {
      await new Promise((r) => setTimeout(r, 1000));
      if (S.job !== j) return;
      try {
        const res = await api.job(j.id);
        if (res.status === 404) { status()?.replaceChildren(h("p", { class: "banner warn", id: "job-unavailable", text: t("al.not_available", { status: 404 }) })); S.job = null; release(); return; }
        j.data = await res.json();
        j.receivedAt = performance.now();
        const { state } = jobProgress(j.data);
        if (status()) drawJob(status());
        if (state === "succeeded") {
          S.job = null;
          if (j.ship && j.data.table_id) computed.show(j.ship, j.data.table_id);
          toast(t("al.job_done")); if (S.tab === "allowable") renderTab(); return;
        }
        if (["failed", "cancelled", "interrupted"].includes(state)) {
          S.job = null;
          status()?.replaceChildren(state === "cancelled"
            ? h("p", { class: "banner info", id: "job-cancelled", text: t("al.job_cancelled") })
            : h("p", { class: "banner error", id: "job-error", text: t("al.job_failed", { msg: j.data.error || state }) }));
          release(); return;
        }
      } catch (e) { /* transient: keep polling */ }
    }
  } finally { clearInterval(ticker); }
}

// ---------------------------------------------------------------- boot --------------------

async function boot() {
  const ls = $("#lang-select");
  for (const [k, v] of Object.entries(LANGS)) ls.append(h("option", { value: k, text: v, selected: k === lang() }));
  ls.addEventListener("change", () => setLang(ls.value));
  applyStatic();
  onLangChange(() => { ls.value = lang(); renderStudyList(); renderMain(); });
  $("#btn-new-study").addEventListener("click", newStudy);
  $("#btn-rename").addEventListener("click", editStudy);
  $("#btn-duplicate").addEventListener("click", duplicateStudy);
  $("#btn-delete").addEventListener("click", deleteStudy);
  document.addEventListener("keydown", (e) => {
    if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === "s") { e.preventDefault(); save(); }
  });
  window.addEventListener("beforeunload", (e) => { if (isDirty()) { e.preventDefault(); e.returnValue = ""; } });
  window.addEventListener("hashchange", onRoute);
  try {
    const [, types] = await Promise.all([loadPorts(), api.shipTypes()]);
    S.shipTypes = types;
    computed.setShipTypes(types);
  } catch (e) {
    $("#main").replaceChildren(h("p", { class: "banner error", role: "alert", text: t("app.offline_api", { msg: errorText(e) }) }));
    return;
  }
  if (!location.hash) {
    let last = null;
    try { last = Number(localStorage.getItem("calmberth.lastStudy")); } catch (_) { /* ignore */ }
    const id = S.ports.some((p) => p.id === last) ? last : S.ports[0]?.id;
    if (id) { navigate(id, "workability"); return; }
  }
  await onRoute();
  setTimeout(() => charts.loadPlotly().catch(() => {}), 0);
}

boot();
