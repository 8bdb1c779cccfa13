"""Headless Chromium for the browser tests: software WebGL, the console
kept, one browser per test module."""
import os
import pathlib

import shutil

import pytest

try:
    from selenium import webdriver
except ImportError:  # the message below says what to install
    webdriver = None


def _chrome():
    missing = [name for name, present in (
        ("python3-selenium", webdriver is not None),
        ("chromium", shutil.which("chromium")),
        ("chromium-driver", shutil.which("chromedriver"))) if not present]
    if missing:
        pytest.fail("the browser tests need " + ", ".join(missing) +
                    ": scripts/setup.sh --tests installs them")
    options = webdriver.ChromeOptions()
    for argument in ("--headless=new", "--use-angle=swiftshader",
                     "--enable-unsafe-swiftshader", "--no-sandbox",
                     "--window-size=1200,720", "--disable-gpu-sandbox"):
        options.add_argument(argument)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(options=options)


@pytest.fixture(scope="module")
def browser():
    driver = _chrome()
    yield driver
    driver.quit()


def program(name):
    """A cdsp program ctest names in the environment (CDSP_EDIT, ...)."""
    path = os.environ.get(name)
    assert path, f"{name} is not set: run the browser tests through ctest"
    return path


def mesh(name):
    return str((pathlib.Path(os.environ["CDSP_CGAL_MESH_DIR"]) / name).resolve())


def screenshot(driver, name):
    """Saves the window as CDSP_SCREENSHOTS/name (the docs' pictures)."""
    folder = os.environ.get("CDSP_SCREENSHOTS")
    if folder:
        pathlib.Path(folder).mkdir(parents=True, exist_ok=True)
        driver.save_screenshot(str(pathlib.Path(folder) / name))


def console_errors(driver):
    return [entry for entry in driver.get_log("browser")
            if entry["level"] == "SEVERE"]


# The canvas as the page drew it: how many pixels differ from the white
# background, and a checksum of every pixel.
CANVAS_PIXELS = """
const canvas = document.getElementById('cdsp-canvas');
const copy = document.createElement('canvas');
copy.width = canvas.width; copy.height = canvas.height;
const context = copy.getContext('2d');
context.drawImage(canvas, 0, 0);
const data = context.getImageData(0, 0, copy.width, copy.height).data;
let drawn = 0, sum = 0;
for (let i = 0; i < data.length; i += 4) {
  if (data[i] < 250 || data[i + 1] < 250 || data[i + 2] < 250) ++drawn;
  sum = (sum * 31 + data[i] * 7 + data[i + 1] * 3 + data[i + 2]) % 1000000007;
}
return [drawn, sum, copy.width * copy.height];
"""
