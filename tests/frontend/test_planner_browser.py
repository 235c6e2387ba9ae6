"""Issue 14 in a real browser (Debian's Chromium via Playwright): what hurt a new planner.

Every expectation is derived from the API or the terminology catalogue, never hard-coded results:
results on hold while inputs are invalid and downloads saying which version they are; name and
description editable, the placeholder banner tied to the climate; Excel tables with Total rows and
columns, per-direction tables, Normalise to 100 %; the job's phases and a time left that moves,
cancel at once; a quick preview asks before it is used and marks the berth preliminary; one
terminology in the app and the PDF, Japanese throughout; charts without cloud buttons; the smaller
items; changing directions and bins.  Screenshots: test-artifacts/screenshots/.
"""

from __future__ import annotations

import copy
import io
import json
import re
import time
from pathlib import Path

import pytest

from test_dashboard_browser import PASTE_JS, bin_labels, copy_of_port_a, live_value, open_study, port_a_id, tsv

pytestmark = pytest.mark.browser

REPO = Path(__file__).resolve().parents[2]
TERMS = json.loads((REPO / "backend" / "calmberth" / "data" / "terminology.json").read_text(encoding="utf-8"))["terms"]


def term(key: str, lang: str) -> str:
    return TERMS[key][lang]


def set_lang(page, lang: str) -> None:  # noqa: ANN001
    if page.evaluate("document.documentElement.lang") != lang:
        page.select_option("#lang-select", lang)
        page.wait_for_function(f"document.documentElement.lang === '{lang}'")


def typed(page, sel: str, value: str) -> None:  # noqa: ANN001
    page.fill(sel, value)


# ---- 1. stale results never look current -------------------------------------------------------

def test_results_are_on_hold_while_inputs_are_invalid_and_downloads_say_their_version(page, api, shot):  # noqa: ANN001
    pid = copy_of_port_a(api, "on hold")
    open_study(page, pid, "workability")
    assert page.locator("#wk-results").get_attribute("class") in (None, "")
    assert page.locator("#dl-version").get_attribute("data-state") == "saved"
    # a grid cell made invalid: everything derived greys out under a banner
    page.click("#tab-climate")
    page.wait_for_selector("#clim-grid input")
    page.fill('#clim-grid input[data-row="1"][data-col="1"]', "abc")
    page.click("#tab-workability")
    page.wait_for_selector("#wk-results.on-hold")
    assert "on hold" in page.locator("#wk-hold").inner_text() and "1 input is not valid" in page.locator("#wk-hold").inner_text()
    opacity = page.evaluate("getComputedStyle(document.querySelector('#wk-results > section')).opacity")
    assert float(opacity) < 0.5
    assert page.locator("#dl-version").get_attribute("data-state") == "unsaved"
    assert "without your unsaved edits" in page.locator("#dl-version").inner_text()
    shot(page, "30_results_on_hold")
    # fixed again: not on hold; the downloads still say the saved study (edits unsaved)
    page.click("#tab-climate")
    page.click("#clim-revert")
    page.click("#tab-workability")
    page.wait_for_selector("#wk-results:not(.on-hold)")
    assert page.locator("#wk-hold").count() == 0
    # the server refusing the study (a total far from 100 %) holds the results too, in the planner's words
    page.click("#tab-climate")
    page.fill('#clim-grid input[data-row="0"][data-col="0"]', "40")
    page.wait_for_selector("#result-error")
    err = page.locator("#result-error").inner_text()
    assert "body." not in err and "joint_distribution_percent" not in err
    assert "Wave climate, all directions together" in err and "must total 100 %" in err
    page.click("#tab-workability")
    page.wait_for_selector("#wk-results.on-hold")
    assert "the study is not valid" in page.locator("#wk-hold").inner_text()
    # Normalise to 100 % (offered in the message) scales every cell: results come back, unsaved
    study = api.get(f"/ports/{pid}/study")
    grid = study["wave_climate"]["joint_distribution_percent"]
    grid["E"][0][0] = 40.0
    total = sum(sum(map(sum, g)) for g in grid.values())
    page.click('#result-error [data-role="normalise"]')
    page.wait_for_selector("#wk-results:not(.on-hold)")
    page.wait_for_selector("#result-error", state="detached")
    want = copy.deepcopy(study)
    for d, g in want["wave_climate"]["joint_distribution_percent"].items():
        want["wave_climate"]["joint_distribution_percent"][d] = [[float(f"{v * 100 / total:.12g}") for v in r] for r in g]
    expected = api.post("/workability", want)
    for r in expected["results"]:
        assert live_value(page, r["berth"], r["scenario"], r["method"]) == f'{r["workability_percent"]:.1f}'
    assert page.locator("#save-status").get_attribute("data-state") == "dirty"
    page.click("#tab-climate")
    assert page.locator("#clim-total").inner_text().startswith("All directions: 100.00 %")


# ---- 3. name and description, placeholder banner -------------------------------------------------

def test_name_and_description_are_editable_and_the_placeholder_banner_follows_the_climate(page, api, shot):  # noqa: ANN001
    open_study(page, port_a_id(api))
    page.click("#btn-new-study")
    page.fill("#new-name", "Harbour C")
    page.fill("#new-dirs", "N, E")
    page.fill("#new-desc", "")
    # the height-bin row stays on one line
    row = page.locator("#new-hbins-row").bounding_box()
    assert row["height"] < 45, row
    page.click("dialog[open] [data-role=ok]")
    page.wait_for_selector("#study-name:text('Harbour C')")
    page.wait_for_selector("#placeholder-banner")
    pid = next(p["id"] for p in api.get("/ports") if p["name"] == "Harbour C")
    assert api.get(f"/ports/{pid}")["description"] == ""
    assert page.locator("#study-desc").inner_text() == "No description."
    assert "1 berth · 1 scenario · 2 directions" in page.locator(".study-list").inner_text()
    # name and description from the head's Edit
    page.click("#btn-edit-head")
    page.fill("#rename-name", "Harbour C, phase 1")
    page.fill("#rename-desc", "Wave climate from the 2019-2024 buoy record;\nratios from the physical model.")
    page.click("dialog[open] [data-role=ok]")
    page.wait_for_selector("#study-name:text-is('Harbour C, phase 1')")
    port = api.get(f"/ports/{pid}")
    assert port["name"] == "Harbour C, phase 1" and port["description"].startswith("Wave climate from the 2019-2024 buoy")
    assert "buoy record" in page.locator("#study-desc").inner_text()
    assert page.locator("#save-status").get_attribute("data-state") == "saved"
    shot(page, "31_placeholder_and_description")
    # real data entered: the banner goes (before saving), and stays gone after saving and a reload
    clim = api.get(f"/ports/{pid}/study")["wave_climate"]
    nh, nb = len(clim["height_bins_m"]), len(clim["period_bins_s"])
    grid = [[0.0] * nb for _ in range(nh)]
    grid[1][5], grid[2][6], grid[0][4] = 20.0, 20.0, 10.0
    assert page.evaluate(PASTE_JS, ['#clim-grid input[data-row="0"][data-col="0"]', tsv(grid)]) is True
    page.click('.dir-tabs button[data-dir="E"]')
    assert page.evaluate(PASTE_JS, ['#clim-grid input[data-row="0"][data-col="0"]', tsv(grid)]) is True
    page.wait_for_selector("#placeholder-banner", state="detached")
    page.wait_for_function("!document.querySelector('#btn-save').disabled")
    page.click("#btn-save")
    page.wait_for_selector("#save-status[data-state=saved]")
    page.reload()
    page.wait_for_selector("#study-name")
    assert page.locator("#placeholder-banner").count() == 0
    api.delete(f"/ports/{pid}")


# ---- 4. Excel tables as planners have them --------------------------------------------------------

def test_pasted_total_rows_and_columns_are_left_out_and_checked(page, api, shot):  # noqa: ANN001
    pid = copy_of_port_a(api, "totals")
    study = api.get(f"/ports/{pid}/study")
    clim = study["wave_climate"]
    open_study(page, pid, "climate")
    page.wait_for_selector("#clim-grid input")
    grid = copy.deepcopy(clim["joint_distribution_percent"]["E"])
    grid[0][0], grid[1][1] = 0.10, 0.00
    rows, cols = bin_labels(clim["height_bins_m"]), bin_labels(clim["period_bins_s"])
    col_sums = [round(sum(r[j] for r in grid), 2) for j in range(len(cols))]
    row_sums = [round(sum(r), 2) for r in grid]
    # as Excel has it: a header row and column, a Total column and a Total row with the grand total
    lines = ["\t".join(["H \\ T", *cols, "Total"])]
    lines += ["\t".join([rows[i], *map(str, r), str(row_sums[i])]) for i, r in enumerate(grid)]
    lines.append("\t".join(["Total", *map(str, col_sums), str(round(sum(col_sums), 2))]))
    assert page.evaluate(PASTE_JS, ['#clim-grid input[data-row="0"][data-col="0"]', "\n".join(lines) + "\n"]) is True
    page.wait_for_selector("#paste-totals")
    notes = page.locator("#paste-totals").inner_text()
    assert "“Total”" in notes and "column totals" in notes and "row totals" in notes
    assert page.locator("#paste-total-mismatch").count() == 0
    assert page.locator("#grid-errors").count() == 0
    for (i, j) in ((0, 0), (1, 1), (5, 7), (10, 12)):
        assert float(page.locator(f'#clim-grid input[data-row="{i}"][data-col="{j}"]').input_value() or 0) == grid[i][j]
    shot(page, "32_paste_with_totals")
    # a Total row that does not match the data: kept out, and the columns named
    bad = list(lines)
    last = bad[-1].split("\t")
    last[3] = str(round(float(last[3]) + 0.5, 2))  # the 3-4 s column
    bad[-1] = "\t".join(last)
    assert page.evaluate(PASTE_JS, ['#clim-grid input[data-row="0"][data-col="0"]', "\n".join(bad) + "\n"]) is True
    page.wait_for_selector("#paste-total-mismatch")
    lo, hi = clim["period_bins_s"][2]
    mism = page.locator("#paste-total-mismatch").inner_text()
    assert f"{lo:g}–{hi:g} s: {float(last[3]):.2f} given, {col_sums[2]:.2f} by the cells" in mism, mism
    assert mism.count("given") == 1
    # totals without labels are recognised by one row and column too many that hold the sums
    plain = [[*map(str, r), str(row_sums[i])] for i, r in enumerate(grid)] + [[*map(str, col_sums), str(round(sum(col_sums), 2))]]
    assert page.evaluate(PASTE_JS, ['#clim-grid input[data-row="0"][data-col="0"]', "\n".join("\t".join(r) for r in plain) + "\n"]) is True
    page.wait_for_selector("#paste-totals")
    assert page.locator('#paste-totals li[data-total="row"]').count() == 1 and page.locator('#paste-totals li[data-total="col"]').count() == 1
    assert page.locator("#grid-errors").count() == 0
    page.wait_for_function("!document.querySelector('#btn-save').disabled")
    page.click("#btn-save")
    page.wait_for_selector("#save-status[data-state=saved]")
    assert api.get(f"/ports/{pid}/study")["wave_climate"]["joint_distribution_percent"]["E"] == [[float(v) for v in r] for r in grid]


def test_a_per_direction_table_is_scaled_to_the_directions_share(page, api):  # noqa: ANN001
    pid = copy_of_port_a(api, "per direction")
    study = api.get(f"/ports/{pid}/study")
    g = study["wave_climate"]["joint_distribution_percent"]["SE"]
    share = sum(map(sum, g))
    within = [[v * 100 / share for v in r] for r in g]  # the table as "% of this direction's time"
    open_study(page, pid, "climate")
    page.click('.dir-tabs button[data-dir="SE"]')
    page.wait_for_selector("#clim-grid input")
    text = "\n".join("\t".join(f"{v:.4f}" for v in r) for r in within) + "\n"
    assert page.evaluate(PASTE_JS, ['#clim-grid input[data-row="0"][data-col="0"]', text]) is True
    page.wait_for_selector("#per-dir-offer")
    assert page.locator("#per-dir-share").input_value() == f"{share:.2f}"  # the direction's share before the paste
    page.wait_for_selector("#result-error")  # meanwhile the total is far off: on hold
    page.click("#btn-scale-share")
    page.wait_for_selector("#result-error", state="detached")
    shown = page.locator('.dir-tabs button[data-dir="SE"] .d-share').inner_text()
    assert f"{round(share, 2):.2f}" in shown


# ---- 5. computation progress that tells the truth -------------------------------------------------

JOB = {"id": "job-ph", "kind": "allowable_table", "status": "running", "input_hash": None, "cases_done": 0, "cases_total": 12,
       "progress": 0.0, "elapsed_s": 30.0, "eta_s": None, "error": None, "table_id": None, "cancel_requested": False,
       "executor": "inprocess", "ship": {"ship_type": "general_cargo", "size": 30000}, "criteria_key": "general_cargo",
       "created_at": "2026-01-01T00:00:00Z", "started_at": "2026-01-01T00:00:00Z", "finished_at": None,
       "phase": "hydrodynamics", "phase_done": 5, "phase_total": 20, "phase_elapsed_s": 25.0, "phase_eta_s": 75.0}


def test_job_phases_and_a_time_left_that_moves(page, api, shot):  # noqa: ANN001
    open_study(page, port_a_id(api), "allowable")
    page.select_option("#al-berth", "T")
    page.check("#al-source input[value=computed]")
    page.wait_for_selector("#btn-compute")
    state = {"job": dict(JOB), "answer": True, "cancelled": False, "unanswered": 0}

    def job_route(route):  # noqa: ANN001
        if not state["answer"]:  # the server busy: no answer (the poll fails; the page keeps counting)
            state["unanswered"] += 1
            return route.abort()
        route.fulfill(status=200, content_type="application/json", body=json.dumps(state["job"]))

    page.route("**/api/v1/allowable/jobs", lambda r: r.fulfill(status=202, content_type="application/json", body=json.dumps(
        {"cached": False, "deduplicated": False, "table_id": None, "job": JOB, "table": None})))
    page.route("**/api/v1/jobs/job-ph", job_route)
    page.route("**/api/v1/jobs/job-ph/cancel", lambda r: (state.update(cancelled=True),
                                                          r.fulfill(status=200, content_type="application/json", body=json.dumps(state["job"])))[1])
    page.click("#btn-compute")
    page.wait_for_selector("#job-steps li.current[data-phase=hydrodynamics]")
    label = page.locator("#job-progress")
    page.wait_for_function("document.querySelector('#job-progress')?.textContent.includes('frequency 5 / 20')")
    assert page.locator("#job-status [role=progressbar]").get_attribute("aria-valuenow") == "5"
    assert page.locator("#job-status [role=progressbar]").get_attribute("aria-valuemax") == "20"
    # no answers for a while: elapsed and the time left still move (the issue: they froze at 0 / 12)
    state["answer"] = False
    first = label.inner_text()
    e0 = int(re.search(r"(\d+) s elapsed", first).group(1))
    # Wait for the figure to move rather than for a fixed time: a loaded CI machine may run the
    # page's 1 s ticker late (a fixed 2.6 s wait failed there once), but a ticker that never runs
    # (the issue) still fails here, after 20 s.
    page.wait_for_function("(e0) => { const m = document.querySelector('#job-progress')?.textContent.match(/(\\d+) s elapsed/);"
                           " return m && Number(m[1]) >= e0 + 2; }", arg=e0, timeout=20_000)
    later = label.inner_text()
    assert state["unanswered"] >= 1, "the page did not poll while the server was silent"
    left0 = int(re.search(r"about (\d+) s left", first).group(1))
    left1 = int(re.search(r"about (\d+) s left", later).group(1))
    assert left1 <= left0 - 2, (first, later)
    assert not re.search(r"\b(null|undefined|NaN)\b", page.locator("#job-status").inner_text())
    shot(page, "33_job_hydrodynamics")
    shot(page, "33_job_area", selector="#job-area")
    # then the simulations, with the whole job's time left
    state["answer"] = True
    state["job"] = {**JOB, "phase": "simulating", "phase_done": 6, "phase_total": 12, "cases_done": 6, "progress": 0.5,
                    "elapsed_s": 80.0, "eta_s": 40.0, "phase_eta_s": 40.0}
    page.wait_for_selector("#job-steps li.current[data-phase=simulating]")
    page.wait_for_function("document.querySelector('#job-progress')?.textContent.startsWith('Simulating: case 6 / 12')")
    assert page.locator("#job-steps li[data-phase=hydrodynamics]").get_attribute("class") == "done"
    # cancel says so at once, and the end says cancelled (not failed)
    page.click("#btn-job-cancel")
    assert label.inner_text() == "Cancelling…"
    assert page.locator("#btn-job-cancel").is_disabled()
    for _ in range(100):  # the POST /jobs/{id}/cancel goes out right after the click
        if state["cancelled"]:
            break
        page.wait_for_timeout(50)
    assert state["cancelled"]
    state["job"] = {**state["job"], "status": "cancelled", "cancel_requested": True, "eta_s": None}
    page.wait_for_selector("#job-cancelled")
    assert "cancelled" in page.locator("#job-cancelled").inner_text()


@pytest.fixture(scope="module")
def quick_table(server: str, db_url: str) -> str:
    """A quick-preview computed table of P2's tanker 5,000 DWT (coarse mesh, 120 s records, made-up
    maxima: no solver), stored as a job would store it."""
    from calmberth.allowable.request import SolverSettings, WaveGrid, catalogue_request
    from calmberth.db.session import make_engine, make_session_factory
    from calmberth.jobs.service import table_row_from_computed
    from calmberth.jobs.testing import synthetic_table

    req = catalogue_request("tanker", 5000, grid=WaveGrid(heights_m=(0.1, 0.3, 0.5), periods_s=(6, 12), angles_deg=(30, 60)),
                            solver=SolverSettings(mesh="coarse", duration_s=120, ramp_s=30, n_components=64, memory_s=30,
                                                  n_records=1, seed=11))
    engine = make_engine(db_url)
    try:
        with make_session_factory(engine)() as s:
            row = table_row_from_computed(synthetic_table(req), req)
            s.add(row)
            s.commit()
            return row.id
    finally:
        engine.dispose()


def test_a_quick_preview_asks_before_use_and_marks_the_berth_preliminary(page, api, quick_table, shot):  # noqa: ANN001
    pid = copy_of_port_a(api, "preview")
    open_study(page, pid, "allowable")
    page.check("#al-source input[value=computed]")
    item = page.locator(f'#ct-list li[data-table-id="{quick_table}"]')
    item.wait_for()
    assert item.locator('[data-role="quick"]').inner_text() == "quick preview"
    assert "Tanker 5,000 DWT — criteria set: tanker, coastal" in item.locator(".ct-name").inner_text()  # words, not keys
    assert "tanker_coastal" not in item.inner_text()
    if item.locator('[data-role="show"]').count():
        item.locator('[data-role="show"]').click()
    page.wait_for_function("document.querySelector('#chart-allow .gtitle')?.textContent.includes('quick preview')")
    item = page.locator(f'#ct-list li[data-table-id="{quick_table}"]')
    # Use for the berth asks first; Cancel leaves the berth as it was
    item.locator('[data-role="use"]').click()
    page.wait_for_selector("dialog[open] #preview-confirm-msg")
    assert "preliminary" in page.locator("#preview-confirm-msg").inner_text()
    shot(page, "34_preview_confirm", full_page=False)
    page.click("dialog[open] [data-role=cancel]")
    assert page.locator("#save-status").get_attribute("data-state") == "saved"
    page.locator(f'#ct-list li[data-table-id="{quick_table}"] [data-role="use"]').click()
    page.click("dialog[open] [data-role=ok]")
    page.wait_for_selector("#live-table th .prelim")
    assert page.locator("#live-table th .prelim").count() == 1
    assert page.locator("#live-table th", has=page.locator(".prelim")).inner_text().startswith("P2")
    page.click("#tab-workability")
    page.wait_for_selector('#wk-table tr[data-berth="P2"] th .prelim')
    assert page.locator('#wk-table tr[data-berth="P3"] th .prelim').count() == 0
    page.click("#tab-berths")
    assert "preliminary" in page.locator('#berth-table tr[data-berth="P2"]').inner_text()
    page.click("#btn-save")
    page.wait_for_selector("#save-status[data-state=saved]")
    used = api.get(f"/ports/{pid}/study")["berths"][0]["allowable_heights"]
    assert used["source"] == "computed" and used["table_id"] == quick_table
    # the report marks it too
    import urllib.request

    from pypdf import PdfReader

    with urllib.request.urlopen(f"{page.url.split('/#')[0]}/api/v1/ports/{pid}/report.pdf") as r:
        text = "\n".join(p.extract_text() for p in PdfReader(io.BytesIO(r.read())).pages)
    assert "P2 * (preliminary)" in text and "quick preview" in text


# ---- 6. Japanese throughout, one terminology ---------------------------------------------------------

def avoided(lang: str) -> list[tuple[str, re.Pattern]]:
    return [(k, re.compile(p)) for k, v in TERMS.items() for p in v.get(f"avoid_{lang}", [])]


def test_japanese_throughout_with_the_terms_of_the_report(page, api, synthetic_table, shot):  # noqa: ANN001
    pid = port_a_id(api)
    open_study(page, pid)
    set_lang(page, "ja")
    # every string of the app in both languages: terms expanded, none of the synonyms ruled out
    strings = page.evaluate("window.__i18n.allStrings()")
    assert {k for k, _ in strings["en"]} == {k for k, _ in strings["ja"]}
    for lang in ("en", "ja"):
        for key, s in strings[lang]:
            assert "{{" not in s, (lang, key, s)
            for tkey, pat in avoided(lang):
                assert not pat.search(s), f"{lang} {key}: {s!r} uses a synonym of {tkey!r} ({pat.pattern})"
    # what the planner sees on every tab, in Japanese: no internal keys, no ruled-out synonyms
    seen = []
    for tab in ("workability", "climate", "berths", "allowable"):
        page.click(f"#tab-{tab}")
        page.wait_for_timeout(700)
        seen.append(page.locator("body").inner_text())
    page.check("#al-source input[value=computed]")
    page.select_option("#al-berth", "T")
    page.check("#al-source input[value=computed]")
    page.wait_for_selector("#ct-list li")
    shot(page, "35_japanese_computed_list")
    seen.append(page.locator("body").inner_text())
    text = "\n".join(seen)
    for raw in ("before_breakwater", "after_breakwater", "container_lolo", "general_cargo", "tanker_coastal", "Before breakwater",
                "Worked example"):
        assert raw not in text, raw
    for tkey, pat in avoided("ja"):
        assert not pat.search(text), (tkey, pat.pattern, pat.search(text).group(0))
    assert term("example.port_a.description", "ja") in text  # Port A's description in Japanese
    # dates per locale (the computed table's date in the Japanese form), sizes grouped
    created = next(t for t in api.get("/allowable-tables?source=computed") if t["id"] == synthetic_table)["created_at"]
    y, m, d = int(created[:4]), int(created[5:7]), int(created[8:10])
    meta = page.locator(f'#ct-list li[data-table-id="{synthetic_table}"] .ct-meta').inner_text()
    assert f"{y}/{m:02d}/{d:02d}" in meta or f"{y}/{m}/{d}" in meta, meta
    assert "30,000" in text
    # the same key, the same word in the app and the PDF
    import urllib.request

    from pypdf import PdfReader

    with urllib.request.urlopen(f"{page.url.split('/#')[0]}/api/v1/ports/{pid}/report.pdf?lang=ja") as r:
        pdf = "\n".join(p.extract_text() for p in PdfReader(io.BytesIO(r.read())).pages)
    for key in ("standard_limit", "allowable_height", "workability", "downtime", "berth", "scenario", "before_breakwater",
                "after_breakwater", "wave_height_ratio", "joint_distribution", "occurrence", "wave_climate", "direction"):
        w = term(key, "ja")
        assert w in text, f"app lacks {key} = {w}"
        assert w in pdf.replace("\n", ""), f"PDF lacks {key} = {w}"
    for tkey, pat in avoided("ja"):
        assert not pat.search(pdf), (tkey, pat.pattern)
    set_lang(page, "en")


def test_charts_have_no_cloud_buttons_and_speak_the_language(page, api, shot):  # noqa: ANN001
    open_study(page, port_a_id(api))
    page.wait_for_selector("#chart-wk[data-rendered]", timeout=15000)
    for sel in ("#chart-wk", "#chart-bydir", "#chart-dist"):
        page.wait_for_selector(f"{sel}[data-rendered]", timeout=15000)
        bar = page.locator(f"{sel} .modebar")
        names = bar.locator(".modebar-btn").evaluate_all("els => els.map(e => e.getAttribute('data-title'))")
        assert names == ["Download plot as a PNG", "Download plot as an SVG", "Reset axes"], names
        assert bar.locator("a[href*='plotly'], .modebar-btn--logo").count() == 0
        html = page.locator(sel).inner_html()
        for banned in ("sendDataToCloud", "Edit in Chart Studio", "chart-studio", "plot.ly"):
            assert banned not in html, banned
        tab_stops = page.locator(f"{sel} a, {sel} button, {sel} [tabindex]:not([tabindex='-1'])").count()
        assert tab_stops <= 3, tab_stops
    with page.expect_download() as dl:
        page.locator("#chart-wk .modebar-btn[data-title='Download plot as an SVG']").click(force=True)
    assert dl.value.suggested_filename.endswith(".svg")
    set_lang(page, "ja")
    page.wait_for_function("document.querySelector('#chart-wk .gtitle')?.textContent.includes('稼働率')")
    titles = page.locator("#chart-wk .modebar .modebar-btn").evaluate_all("els => els.map(e => e.getAttribute('data-title'))")
    assert titles == ["PNGファイルでダウンロード", "SVG ファイルでダウンロード", "軸をリセット"], titles
    set_lang(page, "en")


# ---- 8. the smaller items ---------------------------------------------------------------------------

def test_smaller_items(page, api, shot):  # noqa: ANN001
    pid = copy_of_port_a(api, "small")
    open_study(page, pid, "berths")
    # no developer timing in the live strip
    assert not re.search(r"\d+ ms\b", page.locator("#live").inner_text())
    # a too-short per-period ratio list: a specific message, shown (not only as a tooltip)
    nb = len(api.get(f"/ports/{pid}/study")["wave_climate"]["period_bins_s"])
    sel = 'input[data-scenario="before_breakwater"][data-berth="P3"][data-dir="SE"]'
    page.fill(sel, "0.2 0.3 0.4")
    box = page.locator('.ratio-errors[data-scenario="before_breakwater"]')
    box.wait_for()
    msg = box.inner_text()
    assert "3 ratios given" in msg and f"one per period bin ({nb})" in msg and "berth P3, direction SE" in msg
    page.fill(sel, "0,2")
    assert "decimal comma is not read as a number" in box.inner_text()
    shot(page, "36_ratio_errors")
    page.fill(sel, "0.2")
    page.wait_for_selector('.ratio-errors[data-scenario="before_breakwater"] .banner', state="detached")
    # a paste with bad cells is not a green success
    page.click("#tab-climate")
    page.wait_for_selector("#clim-grid input")
    page.evaluate(PASTE_JS, ['#clim-grid input[data-row="0"][data-col="0"]', "0.03\tabc\n-1\t0,5\n"])
    ok = page.locator("#paste-ok")
    assert "3 cells are not valid" in ok.inner_text() and "warn" in ok.get_attribute("class")
    assert "ok" not in ok.get_attribute("class").split()
    # scenario keys stay internal: the labels are shown
    page.click("#tab-berths")
    assert page.locator(".scenario-block .sc-key").first.inner_text() == "Label"
    assert page.locator('input#sc-label-0').input_value() == "Before breakwater"


def test_directions_and_bins_of_an_existing_study(page, api, shot):  # noqa: ANN001
    pid = copy_of_port_a(api, "bins")
    before = api.get(f"/ports/{pid}/study")
    open_study(page, pid, "climate")
    page.click("#clim-edit-bins")
    page.wait_for_selector("dialog[open] #bins-dirs")
    page.fill("#bins-dirs", "E, ESE, SE, S")
    warn = page.locator("#bins-warnings").inner_text()
    assert "New directions S" in warn and "Removed directions SSE" in warn and "bins change" not in warn
    shot(page, "37_directions_and_bins", full_page=False)
    page.click("dialog[open] [data-role=ok]")
    page.wait_for_selector('.dir-tabs button[data-dir="S"]')
    assert page.locator('.dir-tabs button[data-dir="SSE"]').count() == 0
    page.wait_for_selector("#result-error")  # SSE's share went with it: the total is off
    assert not re.search(r"\bnull\b", page.locator("#clim-total").inner_text())
    page.click('#result-error [data-role="normalise"]')
    page.wait_for_selector("#result-error", state="detached")
    page.click("#tab-berths")
    assert page.locator('input[data-scenario="after_breakwater"][data-berth="T"][data-dir="S"]').input_value() == "1"
    page.fill('input[data-scenario="after_breakwater"][data-berth="T"][data-dir="S"]', "0.3")
    page.wait_for_function("!document.querySelector('#btn-save').disabled")
    page.click("#btn-save")
    page.wait_for_selector("#save-status[data-state=saved]")
    st = api.get(f"/ports/{pid}/study")
    assert st["wave_climate"]["directions"] == ["E", "ESE", "SE", "S"]
    assert st["wave_climate"]["height_bins_m"] == before["wave_climate"]["height_bins_m"]
    assert st["scenarios"][1]["wave_height_ratio"]["T"]["S"] == 0.3
    assert all(v == 0 for r in st["wave_climate"]["joint_distribution_percent"]["S"] for v in r)
    # changing the period bins clears the distribution (said before it happens)
    page.click("#tab-climate")
    page.click("#clim-edit-bins")
    page.fill("#bins-p", "0, 4, 8, 12, 16")
    assert "bins change" in page.locator("#bins-warnings").inner_text()
    assert "per-period ratio" in page.locator("#bins-warnings").inner_text()
    page.click("dialog[open] [data-role=cancel]")


# ---- the screens, for the docs and for a person to look at ------------------------------------------

@pytest.mark.parametrize("lang", ["en", "ja"])
@pytest.mark.parametrize("size", [(1440, 900), (1024, 700)])
def test_screens_in_both_languages_and_sizes(browser, server, api, shot, lang, size):  # noqa: ANN001
    ctx = browser.new_context(viewport={"width": size[0], "height": size[1]}, base_url=server)
    ctx.add_init_script(f"localStorage.setItem('calmberth.lang', '{lang}')")
    page = ctx.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    try:
        for tab in ("workability", "climate", "berths", "allowable"):
            open_study(page, port_a_id(api), tab)
            page.wait_for_timeout(1200)
            over = page.evaluate("document.documentElement.scrollWidth - document.documentElement.clientWidth")
            assert over <= 1, f"{lang} {size} {tab}: {over}px wider than the window"
            body = page.locator("body").inner_text()
            assert not re.search(r"\b(null|undefined|NaN)\b|\{\w+\}", body), re.search(r".{30}\b(null|undefined|NaN)\b|\{\w+\}.{0,30}", body)
            shot(page, f"40_{lang}_{size[0]}_{tab}", full_page=False)
        assert not errors, errors
    finally:
        ctx.close()
