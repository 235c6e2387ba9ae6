"""The dashboard in a real browser (Chromium via Playwright) against the running app.

Numbers are never hard-coded: what the page shows is compared with what the API answers for the
same study.  Timings are measured in the browser (performance.now()) and written to
test-artifacts/timings.json (see docs/frontend.md); the bounds asserted here are only sanity
bounds.
"""

from __future__ import annotations

import copy
import io
import statistics
import time

import pytest

pytestmark = pytest.mark.browser

PASTE_JS = """([sel, text]) => {
  const el = document.querySelector(sel);
  el.focus();
  const dt = new DataTransfer();
  dt.setData('text/plain', text);
  const ev = new ClipboardEvent('paste', {clipboardData: dt, bubbles: true, cancelable: true});
  el.dispatchEvent(ev);
  return ev.defaultPrevented;
}"""

EDIT_AND_WAIT_JS = """async ([sel, value]) => {
  const inp = document.querySelector(sel);
  const seq0 = Number(document.body.dataset.computeSeq || 0);
  const t0 = performance.now();
  inp.focus();
  inp.value = value;
  inp.dispatchEvent(new Event('input', {bubbles: true}));
  await new Promise((res) => {
    const check = () => (Number(document.body.dataset.computeSeq || 0) > seq0 ? res() : requestAnimationFrame(check));
    check();
  });
  return {total: performance.now() - t0, network: window.__calmberth.lastNetworkMs, app: window.__calmberth.lastUpdateMs};
}"""


def port_a_id(api) -> int:  # noqa: ANN001
    return next(p["id"] for p in api.get("/ports") if p["name"] == "Port A")


def copy_of_port_a(api, name: str) -> int:  # noqa: ANN001
    return api.post(f"/ports/{port_a_id(api)}/duplicate", {"name": f"{name} {time.time_ns()}"})["id"]


def open_study(page, port_id: int, tab: str = "workability") -> None:  # noqa: ANN001
    page.goto(f"/#/study/{port_id}/{tab}")
    page.wait_for_selector(f"#tab-{tab}[aria-selected=true]")
    page.wait_for_selector("#live-table td[data-berth] .allow:not(:text('–'))")


def live_value(page, berth: str, scenario: str, method: str) -> str:  # noqa: ANN001
    txt = page.locator(f'#live-table td[data-berth="{berth}"][data-scenario="{scenario}"] [data-method="{method}"]').inner_text()
    return txt.replace("%", "").strip()


def tsv(grid: list[list[float]], rows: list[str] | None = None, cols: list[str] | None = None) -> str:
    lines = []
    if cols:
        lines.append("\t".join(["", *cols]))
    for i, r in enumerate(grid):
        cells = [str(v) for v in r]
        lines.append("\t".join(([rows[i]] if rows else []) + cells))
    return "\n".join(lines) + "\n"


def bin_labels(bins: list[list[float | None]]) -> list[str]:
    return [f"{a}-{b}" if b is not None else f">{a}" for a, b in bins]


# ------------------------------------------------------------------------------------------


def test_port_a_shows_the_apis_workability(page, api, shot, timings):  # noqa: ANN001
    pid = port_a_id(api)
    expected = api.get(f"/ports/{pid}/workability")
    page.goto("/")
    page.wait_for_selector("#wk-table td[data-method]")
    opened_ms = page.evaluate("window.__calmberth.resultsShownAt")
    app_open_ms = page.evaluate("window.__calmberth.openMs")
    assert page.locator("#study-name").inner_text() == "Port A"
    seen = set()
    for r in expected["results"]:
        cell = page.locator(f'#wk-table tr[data-berth="{r["berth"]}"][data-scenario="{r["scenario"]}"] td[data-method="{r["method"]}"]')
        assert cell.locator(".wk-val").inner_text() == f'{r["workability_percent"]:.1f}'
        assert cell.locator(".badge").inner_text() in ("meets", "misses")
        assert (cell.locator(".badge").inner_text() == "meets") == r["meets_target"]
        down = page.locator(f'#wk-table tr[data-berth="{r["berth"]}"][data-scenario="{r["scenario"]}"] td[data-downtime="{r["method"]}"]')
        assert down.inner_text() == f'{r["downtime_days_per_year"]:.1f}'
        assert live_value(page, r["berth"], r["scenario"], r["method"]) == f'{r["workability_percent"]:.1f}'
        seen.add(r["berth"])
    assert seen == {"P2", "P3", "T"}
    # the charts: bars with the target line, direction breakdown, shaded distribution
    for sel in ("#chart-wk", "#chart-bydir", "#chart-dist"):
        page.wait_for_selector(f"{sel}[data-rendered]", timeout=15000)
    assert "97.5" in page.locator("#chart-wk .gtitle").text_content()
    rows = page.locator("#wk-dir-table tbody tr")
    assert rows.count() == len(expected["directions"])
    p2 = next(r for r in expected["results"] if r["berth"] == "P2" and r["method"] == "allowable_height")
    ese = page.locator('#wk-dir-table tr[data-dir="ESE"] td').nth(2).inner_text()
    assert ese == f'{p2["by_direction"]["ESE"]["workability_within_direction_percent"]:.1f}'
    shot(page, "01_workability")
    timings["open_port_a_results_visible_ms"] = round(opened_ms, 1)
    timings["open_port_a_app_ms"] = round(app_open_ms, 1)
    assert opened_ms < 5000  # sanity bound; the target (1 s) is recorded in docs/frontend.md


def test_editing_a_ratio_updates_the_result(page, api, shot, timings):  # noqa: ANN001
    pid = copy_of_port_a(api, "ratio edit")
    open_study(page, pid, "berths")
    study = api.get(f"/ports/{pid}/study")
    before = live_value(page, "P2", "before_breakwater", "allowable_height")
    page.wait_for_function("window.Plotly !== undefined", timeout=15000)  # steady state: plotly parsed
    sel = 'input[data-scenario="before_breakwater"][data-berth="P2"][data-dir="ESE"]'
    measures = []
    for v in ("0.50", "0.40", "0.35", "0.31", "0.30"):
        measures.append(page.evaluate(EDIT_AND_WAIT_JS, [sel, v]))
    edited = copy.deepcopy(study)
    edited["scenarios"][0]["wave_height_ratio"]["P2"]["ESE"] = 0.30
    want = api.post("/workability", edited)
    for r in want["results"]:
        assert live_value(page, r["berth"], r["scenario"], r["method"]) == f'{r["workability_percent"]:.1f}'
    assert live_value(page, "P2", "before_breakwater", "allowable_height") != before
    # an invalid ratio is marked, holds the result and cannot be saved
    page.fill(sel, "0")
    assert page.locator(sel).get_attribute("aria-invalid") == "true"
    page.wait_for_selector("#live-stale")
    assert page.locator("#btn-save").is_disabled()
    page.fill(sel, "0.3")
    page.wait_for_selector("#live-stale", state="detached")
    page.wait_for_function("!document.querySelector('#btn-save').disabled")
    shot(page, "03_berths_scenarios")
    page.click("#btn-save")
    page.wait_for_selector("#save-status[data-state=saved]")
    assert api.get(f"/ports/{pid}/study")["scenarios"][0]["wave_height_ratio"]["P2"]["ESE"] == 0.3
    totals = [m["total"] for m in measures]
    timings["ratio_edit_to_result_ms"] = {"median": round(statistics.median(totals), 1), "max": round(max(totals), 1),
                                          "network_median": round(statistics.median(m["network"] for m in measures), 1),
                                          "samples": [round(x, 1) for x in totals]}
    assert statistics.median(totals) < 2000  # sanity bound; the target (200 ms) is in docs/frontend.md


def test_pasting_a_distribution(page, api, shot, timings):  # noqa: ANN001
    pid = copy_of_port_a(api, "paste")
    study = api.get(f"/ports/{pid}/study")
    clim = study["wave_climate"]
    open_study(page, pid, "climate")
    page.wait_for_selector("#clim-grid input")
    grid = copy.deepcopy(clim["joint_distribution_percent"]["E"])
    grid[0][0], grid[1][1] = 0.10, 0.00  # move 0.03 + 0.03 of time: total changes by +0.04 pp
    text = tsv(grid, bin_labels(clim["height_bins_m"]), bin_labels(clim["period_bins_s"]))
    page.wait_for_selector("#chart-heat[data-rendered]", timeout=15000)  # steady state: plotly parsed
    seq0 = int(page.evaluate("Number(document.body.dataset.computeSeq || 0)"))
    t0 = page.evaluate("performance.now()")
    assert page.evaluate(PASTE_JS, ['#clim-grid input[data-row="3"][data-col="4"]', text]) is True
    page.wait_for_function(f"Number(document.body.dataset.computeSeq || 0) > {seq0}")
    paste_ms = page.evaluate("performance.now()") - t0
    assert page.locator("#paste-ok").is_visible()
    assert page.locator('#clim-grid input[data-row="0"][data-col="0"]').input_value() == "0.1"
    assert page.locator("#grid-errors").count() == 0
    share = sum(map(sum, grid))
    assert page.locator("#clim-grid tfoot td.grand").inner_text() == f"{share:.2f}"
    edited = copy.deepcopy(study)
    edited["wave_climate"]["joint_distribution_percent"]["E"] = grid
    want = api.post("/workability", edited)
    for r in want["results"]:
        assert live_value(page, r["berth"], r["scenario"], r["method"]) == f'{r["workability_percent"]:.1f}'
    page.wait_for_selector("#chart-heat[data-rendered]", timeout=15000)
    shot(page, "02_wave_climate")
    # a smaller block goes where the cursor is; values without headers
    assert page.evaluate(PASTE_JS, ['#clim-grid input[data-row="10"][data-col="11"]', "0\t0\n"]) is True
    assert page.locator("#paste-ok").is_visible()
    page.click("#btn-save")
    page.wait_for_selector("#save-status[data-state=saved]")
    assert api.get(f"/ports/{pid}/study")["wave_climate"]["joint_distribution_percent"]["E"][0][0] == 0.1
    timings["paste_to_result_ms"] = round(paste_ms, 1)


def test_a_bad_paste_is_refused_with_a_reason(page, api, shot):  # noqa: ANN001
    pid = copy_of_port_a(api, "bad paste")
    stored = api.get(f"/ports/{pid}/study")
    open_study(page, pid, "climate")
    page.wait_for_selector("#clim-grid input")
    # bad cells: marked in place with the reason; nothing computed or saved
    page.evaluate(PASTE_JS, ['#clim-grid input[data-row="0"][data-col="0"]', "0.03\tabc\n-1\t0,5\n"])
    errors = page.locator("#grid-errors")
    errors.wait_for()
    text = errors.inner_text()
    assert "3 invalid cells" in text
    assert "not a number" in text and "negative" in text and "decimal comma" in text
    bad = page.locator('#clim-grid input[data-row="0"][data-col="1"]')
    assert bad.get_attribute("aria-invalid") == "true"
    assert "not a number" in bad.get_attribute("title")
    assert page.locator("#save-status").get_attribute("data-state") == "invalid"
    assert page.locator("#btn-save").is_disabled()
    assert page.locator("#live-stale").is_visible()
    assert page.locator('.dir-tabs button[data-dir="E"] .d-bad').inner_text().endswith("3")
    shot(page, "04_bad_paste")
    page.keyboard.press("Control+s")
    assert api.get(f"/ports/{pid}/study") == stored
    # a block that does not fit is refused as a whole, with the reason
    page.click("#clim-revert")
    page.wait_for_selector("#grid-errors", state="detached")
    before = page.locator('#clim-grid input[data-row="10"][data-col="12"]').input_value()
    page.evaluate(PASTE_JS, ['#clim-grid input[data-row="10"][data-col="12"]', "1\t2\t3\n4\t5\t6\n"])
    msg = page.locator("#paste-error")
    msg.wait_for()
    assert "does not fit" in msg.inner_text()
    assert page.locator('#clim-grid input[data-row="10"][data-col="12"]').input_value() == before
    # a total far from 100 % is reported by the server and not saved either
    page.fill('#clim-grid input[data-row="0"][data-col="0"]', "40")
    page.wait_for_selector("#result-error")
    assert "100 %" in page.locator("#result-error").inner_text()
    assert page.locator("#btn-save").is_disabled()
    assert api.get(f"/ports/{pid}/study") == stored


def test_upload_csv_and_xlsx(page, api, tmp_path):  # noqa: ANN001
    openpyxl = pytest.importorskip("openpyxl")
    pid = copy_of_port_a(api, "upload")
    clim = api.get(f"/ports/{pid}/study")["wave_climate"]
    open_study(page, pid, "climate")
    page.wait_for_selector("#clim-grid input")
    grid = copy.deepcopy(clim["joint_distribution_percent"]["E"])
    rows, cols = bin_labels(clim["height_bins_m"]), bin_labels(clim["period_bins_s"])
    bad = copy.deepcopy(grid)
    bad[2][3] = "x"
    csv = "\n".join(",".join(map(str, [""] + cols)) if i == 0 else ",".join(map(str, [rows[i - 1], *bad[i - 1]]))
                    for i in range(len(rows) + 1))
    f = tmp_path / "E.csv"
    f.write_text(csv)
    page.set_input_files("#clim-file", str(f))
    page.wait_for_selector("#grid-errors")
    assert "not a number" in page.locator("#grid-errors").inner_text()
    assert page.locator('#clim-grid input[data-row="2"][data-col="3"]').get_attribute("aria-invalid") == "true"
    # a wrong shape is refused as a whole
    f2 = tmp_path / "short.csv"
    f2.write_text("1,2\n3,4\n5,6\n")
    page.set_input_files("#clim-file", str(f2))
    page.wait_for_selector("#paste-error")
    assert "expected 11 rows" in page.locator("#paste-error").inner_text()
    # XLSX with one sheet per direction: the direction's sheet is read
    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "SSE"
    ws.append([1, 2])
    ws = wb.create_sheet("E")
    ws.append(["H \\ T", *cols])
    grid[0][0] = 0.05
    for label, r in zip(rows, grid):
        ws.append([label, *r])
    x = tmp_path / "climate.xlsx"
    wb.save(x)
    page.set_input_files("#clim-file", str(x))
    page.wait_for_selector("#paste-ok")
    assert "sheet “E”" in page.locator("#paste-ok").inner_text()
    page.wait_for_selector("#grid-errors", state="detached")
    assert page.locator('#clim-grid input[data-row="0"][data-col="0"]').input_value() == "0.05"


def test_language_switch_is_remembered(page, api, shot):  # noqa: ANN001
    open_study(page, port_a_id(api))
    assert page.locator("#tab-workability").inner_text() == "Workability"
    page.select_option("#lang-select", "ja")
    page.wait_for_function("document.documentElement.lang === 'ja'")
    assert page.locator("#tab-workability").inner_text() == "稼働率"
    assert page.locator("#tab-climate").inner_text() == "波浪条件"
    assert page.locator("#btn-new-study").inner_text() == "新規作成"
    page.wait_for_selector("#chart-wk[data-rendered]", timeout=15000)
    page.wait_for_function("document.querySelector('#chart-wk .gtitle')?.textContent.includes('稼働率')")
    assert "防波堤整備前" in page.locator("#wk-table").inner_text()
    shot(page, "05_japanese_workability")
    page.reload()
    page.wait_for_selector("#wk-table td[data-method]")
    assert page.evaluate("document.documentElement.lang") == "ja"
    assert page.locator("#tab-workability").inner_text() == "稼働率"
    assert page.locator("#lang-select").input_value() == "ja"
    page.click("#tab-climate")
    page.wait_for_selector("#clim-grid input")
    assert "結合頻度分布" in page.locator("#clim-grid caption").inner_text()
    page.evaluate(PASTE_JS, ['#clim-grid input[data-row="0"][data-col="0"]', "abc\t1\n"])
    assert "数値ではありません" in page.locator("#grid-errors").inner_text()
    shot(page, "06_japanese_climate_error")
    page.select_option("#lang-select", "en")
    assert page.locator("#tab-climate").inner_text() == "Wave climate"


def test_create_rename_duplicate_delete_a_study(page, api, shot):  # noqa: ANN001
    open_study(page, port_a_id(api))
    page.click("#btn-new-study")
    page.wait_for_selector("dialog[open] #new-name")
    page.fill("#new-name", "Harbour B")
    page.fill("#new-dirs", "N, NE, E")
    shot(page, "07_new_study_dialog", full_page=False)
    page.click("dialog[open] [data-role=ok]")
    page.wait_for_selector("#study-name:text('Harbour B')")
    page.wait_for_selector("#clim-grid input")
    assert page.locator(".dir-tabs button").count() == 3
    created = next(p for p in api.get("/ports") if p["name"] == "Harbour B")
    assert created["directions"] == ["N", "NE", "E"]
    # rename
    page.click("#btn-rename")
    page.fill("#rename-name", "Harbour B, stage 2")
    page.keyboard.press("Enter")
    page.wait_for_selector(".study-list .s-name:text-is('Harbour B, stage 2')")
    assert api.get(f"/ports/{created['id']}")["name"] == "Harbour B, stage 2"
    assert page.locator("#study-name").inner_text() == "Harbour B, stage 2"
    # duplicate (default name '<name> (copy)')
    page.click("#btn-duplicate")
    assert page.input_value("#dup-name") == "Harbour B, stage 2 (copy)"
    page.click("dialog[open] [data-role=ok]")
    page.wait_for_selector("#study-name:text-is('Harbour B, stage 2 (copy)')")
    copy_id = next(p["id"] for p in api.get("/ports") if p["name"] == "Harbour B, stage 2 (copy)")
    # delete asks first: cancel keeps it, confirm removes it
    page.click("#btn-delete")
    page.wait_for_selector("dialog[open]")
    assert "Harbour B, stage 2 (copy)" in page.locator("dialog[open]").inner_text()
    shot(page, "08_delete_confirmation", full_page=False)
    page.click("dialog[open] [data-role=cancel]")
    assert api.get(f"/ports/{copy_id}")["name"] == "Harbour B, stage 2 (copy)"
    page.click("#btn-delete")
    page.click("dialog[open] [data-role=ok]")
    page.wait_for_selector(".study-list .s-name:text-is('Harbour B, stage 2 (copy)')", state="detached")
    assert api.get(f"/ports/{copy_id}")["__status"] == 404
    api.delete(f"/ports/{created['id']}")


def test_berth_editor_and_new_berth(page, api, shot):  # noqa: ANN001
    pid = copy_of_port_a(api, "berths")
    open_study(page, pid, "berths")
    page.click('button[aria-label="Edit P2"]')
    page.wait_for_selector("#ship-props")
    ship = api.get("/ships/tanker/5000")["ship"]
    props = page.locator("#ship-props").inner_text()
    assert f'{ship["L_pp_m"]:.1f} m' in props and f'{ship["fender"]["height_mm"]:.0f} mm' in props
    assert f'{ship["mooring"]["breaking_load_tf"]:.1f} tf' in props
    # Table B.2's "polyester" shown as the rope computed tables take, with the printed name
    assert "polypropylene *" in props and "Table B.2 prints polyester" in page.locator("#rope-of-text").inner_text()
    shot(page, "09_berth_editor")
    page.click("#berth-form button:text('Cancel')")
    # add a berth: a catalogue ship, angles per direction
    page.click("#btn-add-berth")
    page.fill("#ed-name", "P5")
    page.select_option("#ed-type", "general_cargo")
    page.wait_for_selector("#ship-props")
    page.select_option("#ed-size", "10000")
    page.wait_for_selector("#ship-props")
    page.fill("#ed-angle-ESE", "30")
    page.click("#ed-apply")
    page.wait_for_selector('#live-table td[data-berth="P5"] .allow:not(:text("–"))')
    page.fill('input[data-scenario="after_breakwater"][data-berth="P5"][data-dir="ESE"]', "0.2")
    page.wait_for_function("!document.querySelector('#btn-save').disabled")
    page.click("#btn-save")
    page.wait_for_selector("#save-status[data-state=saved]")
    st = api.get(f"/ports/{pid}/study")
    p5 = next(b for b in st["berths"] if b["name"] == "P5")
    assert p5["ship"] == {"ship_type": "general_cargo", "size": 10000.0}
    assert p5["wave_angle_deg"]["ESE"] == 30 and p5["wave_angle_deg"]["E"] == 45
    assert st["scenarios"][1]["wave_height_ratio"]["P5"]["ESE"] == 0.2
    want = api.get(f"/ports/{pid}/workability")
    for r in want["results"]:
        assert live_value(page, r["berth"], r["scenario"], r["method"]) == f'{r["workability_percent"]:.1f}'


def test_allowable_heights_and_the_compute_button(page, api, shot):  # noqa: ANN001
    pid = port_a_id(api)
    open_study(page, pid, "allowable")
    page.wait_for_selector("#chart-allow[data-rendered]", timeout=15000)
    table = api.get("/published-tables/tanker/5000")
    assert page.locator("#chart-allow .scatterlayer .trace").count() == len(table["angles_deg"]) + 1  # + standard limit
    cells = page.locator("#al-values tbody tr").nth(3).locator("td")
    assert cells.nth(5).inner_text() == f'{table["heights_m"][3][5]:.2f} m'
    shot(page, "10_allowable_published")
    page.select_option("#al-berth", "T")
    page.wait_for_function("document.querySelector('#chart-allow .gtitle')?.textContent.includes('30,000')")
    page.check("#al-source input[value=computed]")
    page.wait_for_selector("#btn-compute")
    # The jobs API is mocked here (the real one runs the solver for minutes):
    # 1. a server without it answers 404 -> "not available yet"
    page.route("**/api/v1/allowable/jobs", lambda route: route.fulfill(
        status=404, content_type="application/json", body='{"error": {"code": "not_found", "message": "Not Found", "details": []}}'))
    page.click("#btn-compute")
    page.wait_for_selector("#job-unavailable")
    assert "not available yet" in page.locator("#job-unavailable").inner_text()
    shot(page, "11_allowable_compute_unavailable")
    page.unroute("**/api/v1/allowable/jobs")
    # 2. a job: 202 with the job, then GET /jobs/{id} reports progress
    job = {"id": "job-1", "kind": "allowable_table", "status": "running", "input_hash": None, "cases_done": 3, "cases_total": 120,
           "progress": 0.025, "elapsed_s": 10.0, "eta_s": 390.0, "error": None, "table_id": None, "cancel_requested": False,
           "executor": "inprocess", "ship": {"ship_type": "general_cargo", "size": 30000}, "criteria_key": "general_cargo",
           "created_at": "2026-01-01T00:00:00Z", "started_at": "2026-01-01T00:00:00Z", "finished_at": None}
    import json as _json
    page.route("**/api/v1/allowable/jobs", lambda route: route.fulfill(status=202, content_type="application/json", body=_json.dumps(
        {"cached": False, "deduplicated": False, "table_id": None, "job": job, "table": None})))
    page.route("**/api/v1/jobs/job-1", lambda route: route.fulfill(status=200, content_type="application/json", body=_json.dumps(
        {**job, "cases_done": 60, "progress": 0.5, "eta_s": 125.0})))
    page.click("#btn-compute")
    page.wait_for_selector("#job-status [role=progressbar]")
    page.wait_for_function("document.querySelector('#job-progress')?.textContent.startsWith('60 / 120')")
    assert "2 min left" in page.locator("#job-progress").inner_text()
    assert page.locator("#job-status [role=progressbar]").get_attribute("aria-valuenow") == "60"
    shot(page, "12_allowable_compute_progress")
    page.route("**/api/v1/jobs/job-1", lambda route: route.fulfill(status=200, content_type="application/json", body=_json.dumps(
        {**job, "status": "failed", "error": "solver diverged (test)"})))
    page.wait_for_selector("#job-error")
    assert "solver diverged" in page.locator("#job-error").inner_text()


def test_no_horizontal_overflow_at_1024px(browser, server, api, shot):  # noqa: ANN001
    ctx = browser.new_context(viewport={"width": 1024, "height": 800}, base_url=server, bypass_csp=True)
    page = ctx.new_page()
    try:
        for tab in ("workability", "climate", "berths", "allowable"):
            open_study(page, port_a_id(api), tab)
            page.wait_for_timeout(300)
            over = page.evaluate("document.documentElement.scrollWidth - document.documentElement.clientWidth")
            assert over <= 1, f"{tab}: {over}px wider than the window"
            if tab in ("workability", "climate"):
                shot(page, f"13_1024px_{tab}")
    finally:
        ctx.close()


def test_keyboard_navigation_in_the_grid(page, api):  # noqa: ANN001
    open_study(page, port_a_id(api), "climate")
    page.click('#clim-grid input[data-row="0"][data-col="0"]')
    page.keyboard.press("ArrowDown")
    page.keyboard.press("ArrowRight")
    page.keyboard.press("Enter")
    focused = page.evaluate("[document.activeElement.dataset.row, document.activeElement.dataset.col]")
    assert focused == ["2", "1"]
    assert page.locator('#clim-grid input[data-row="2"][data-col="1"]').get_attribute("aria-label").endswith("(%)")
