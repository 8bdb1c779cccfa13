"""The viewer page of cdsp_edit --html, opened from disk in Chromium."""
import json
import subprocess

import pytest
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select, WebDriverWait

from conftest import (CANVAS_PIXELS, console_errors, mesh, program,
                      screenshot)


@pytest.fixture(scope="module")
def edit(tmp_path_factory):
    """A small edit with fixed vertices and a region, its page and report."""
    out = tmp_path_factory.mktemp("viewer")
    subprocess.run(
        [program("CDSP_EDIT"), "--input=" + mesh("elephant.off"),
         "--op=scale", "--factor=2", "--fix_below=y:-0.38",
         "--region_center=0.25,0.2,0", "--region_radius=0.2",
         "--output=" + str(out / "result.off"),
         "--report=" + str(out / "report.json"),
         "--html=" + str(out / "page.html"), "--quiet"], check=True)
    report = json.loads((out / "report.json").read_text())
    return out / "page.html", report


@pytest.fixture(scope="module")
def page(browser, edit):
    path, report = edit
    browser.get(path.as_uri())
    WebDriverWait(browser, 30).until(lambda d: d.execute_script(
        "return document.getElementById('cdsp-app').dataset.ready === '1'"))
    return browser, report


def test_loads_from_disk_without_console_errors(page):
    browser, _ = page
    assert browser.current_url.startswith("file://")
    assert console_errors(browser) == []


def test_canvas_shows_the_mesh_and_the_field_changes_it(page):
    browser, _ = page
    drawn, shaded_sum, total = browser.execute_script(CANVAS_PIXELS)
    Select(browser.find_element(By.ID, "cdsp-field")).select_by_value("")
    drawn_shaded, shaded, _ = browser.execute_script(CANVAS_PIXELS)
    assert 0.05 * total < drawn_shaded < 0.95 * total
    Select(browser.find_element(By.ID, "cdsp-field")).select_by_value("H")
    drawn_h, colored, _ = browser.execute_script(CANVAS_PIXELS)
    assert drawn_h > 0.05 * total
    assert colored != shaded
    Select(browser.find_element(By.ID, "cdsp-field")).select_by_value("error")
    assert browser.execute_script(CANVAS_PIXELS)[1] != colored
    assert console_errors(browser) == []


def test_the_numbers_shown_equal_the_report(page):
    browser, report = page
    rows = browser.find_elements(By.CSS_SELECTOR, "#cdsp-figures tr")
    assert len(rows) >= 10
    for row in rows:
        key = row.get_attribute("data-key")
        cell = row.find_element(By.TAG_NAME, "td")
        expected = report[key]
        if isinstance(expected, list):
            expected = len(expected)
        expected *= float(cell.get_attribute("data-scale"))
        shown = cell.text
        digits = len(shown.split(".")[1]) if "." in shown else 0
        assert abs(float(shown) - expected) <= 0.5 * 10 ** -digits + 1e-12, key
    assert "σ " + f"{report['sigma']:.3f}" in browser.find_element(
        By.ID, "cdsp-title").text
    points = browser.find_element(By.ID, "cdsp-sigma-plot")
    assert int(points.get_attribute("data-points")) == len(
        report["sigma_per_outer_iteration"])
    fixed = browser.find_element(By.ID, "cdsp-mark-count-fixed").text
    assert f"({report['fixed_vertices']})" in fixed
    region = browser.find_element(By.ID, "cdsp-mark-count-region").text
    assert "(0)" not in region
    flagged = browser.find_element(By.ID, "cdsp-mark-count-flagged").text
    assert f"({len(report['flagged_vertices'])})" in flagged


def test_the_shape_sanity_is_said_where_sigma_cannot_see_it(page):
    browser, report = page
    warning = browser.find_element(By.ID, "cdsp-warning")
    flagged = len(report["flagged_vertices"])
    if report["new_crease_share"] > 0.002:
        assert "new creases" in warning.text
    elif (report["stretched_edges"] or report["rough_vertices"]
          or report["new_creases"]):
        assert f"note: {flagged} vertices flagged" in warning.text
    else:
        assert not warning.is_displayed()
    # A result past the spike level (as the report of one would say).
    browser.execute_script(
        "cdspViewer.showWarning({max_stretch_contrast: 14.2, "
        "max_displacement_roughness: 2, stretched_edges: 9, "
        "rough_vertices: 0, flagged_vertices: [1, 2, 3]})")
    assert warning.text.startswith("warning: the result has spikes")
    assert "14.2" in warning.text
    # Frayed: new creases on 1.5 % of the edges.
    browser.execute_script(
        "cdspViewer.showWarning({max_stretch_contrast: 2, "
        "max_displacement_roughness: 2, stretched_edges: 0, "
        "rough_vertices: 0, new_creases: 458, new_crease_share: 0.0153, "
        "flagged_vertices: [1, 2, 3]})")
    assert warning.text.startswith("warning: the result has 458 new creases")
    assert "1.53 %" in warning.text
    # A result far short of its targets says so first.
    browser.execute_script(
        "cdspViewer.showWarning({max_stretch_contrast: 1, "
        "max_displacement_roughness: 1, stretched_edges: 0, "
        "rough_vertices: 0, flagged_vertices: [], "
        "shortfall: 'sigma 0.111 is below half of its bound 1.000'})")
    assert warning.is_displayed()
    assert warning.text == ("warning: the solve fell short: sigma 0.111 is "
                            "below half of its bound 1.000")
    browser.execute_script("cdspViewer.showWarning(cdspViewer.data.report)")


def test_layout_and_marks_toggle(page):
    browser, _ = page
    Select(browser.find_element(By.ID, "cdsp-field")).select_by_value("H")
    split = browser.execute_script(CANVAS_PIXELS)[1]
    Select(browser.find_element(By.ID, "cdsp-layout")).select_by_value("after")
    after = browser.execute_script(CANVAS_PIXELS)[1]
    assert after != split
    browser.find_element(By.ID, "cdsp-mark-fixed").click()
    assert browser.execute_script(CANVAS_PIXELS)[1] != after
    browser.find_element(By.ID, "cdsp-mark-fixed").click()
    Select(browser.find_element(By.ID, "cdsp-layout")).select_by_value("split")
    Select(browser.find_element(By.ID, "cdsp-field")).select_by_value("error")
    screenshot(browser, "viewer_error.png")
    Select(browser.find_element(By.ID, "cdsp-field")).select_by_value("H")
    screenshot(browser, "viewer.png")
    assert console_errors(browser) == []
