"""cdsp_studio driven through its page in Chromium, and refusing hostile
requests while it keeps serving."""
import http.client
import json
import os
import re
import signal
import socket
import subprocess
import time
import urllib.error
import urllib.request

import numpy as np
import pytest
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select, WebDriverWait

from conftest import console_errors, mesh, program, screenshot

# Under the sanitizers every solve is several times slower.
TIMEOUT = 600


class Server:
    """cdsp_studio on a free port of 127.0.0.1."""

    def __init__(self, *flags):
        self.process = subprocess.Popen(
            [program("CDSP_STUDIO"), "--port=0", *flags],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.process.stdout.readline()
        found = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        assert found, line + self.process.stderr.read()
        self.port = int(found.group(1))
        self.url = f"http://127.0.0.1:{self.port}/"

    def request(self, method, path, body=None, headers=None):
        """(status, parsed JSON or text) of one request."""
        connection = http.client.HTTPConnection("127.0.0.1", self.port,
                                                timeout=60)
        connection.request(method, path, body=body, headers=headers or {})
        response = connection.getresponse()
        data = response.read()
        connection.close()
        if response.getheader("Content-Type", "").startswith(
                "application/json"):
            return response.status, json.loads(data)
        return response.status, data

    def post(self, path, body, **headers):
        return self.request("POST", path, body, {"X-Cdsp": "1", **headers})

    def stop(self):
        self.process.send_signal(signal.SIGINT)
        return self.process.wait(timeout=60)


@pytest.fixture(scope="module")
def studio():
    server = Server("--input=" + mesh("elephant.off"))
    yield server
    assert server.stop() == 128 + signal.SIGINT


def open_studio(browser, url):
    browser.get(url)
    WebDriverWait(browser, 60).until(lambda d: d.execute_script(
        "return document.getElementById('cdsp-app').dataset.ready === '1'"))


def state(browser):
    return browser.execute_script(
        "return document.getElementById('cdsp-app').dataset.state")


def brush(browser, mode, dx, dy):
    """Paints with brush `mode` in a short stroke at (dx, dy) from the
    canvas' centre."""
    browser.find_element(By.ID, "cdsp-brush-" + mode).click()
    browser.execute_script(
        "document.getElementById('cdsp-brush-size').value = '14'")
    canvas = browser.find_element(By.ID, "cdsp-canvas")
    ActionChains(browser).move_to_element_with_offset(canvas, dx, dy) \
        .click_and_hold().move_by_offset(12, 6).move_by_offset(12, 6) \
        .release().perform()
    browser.find_element(By.ID, "cdsp-brush-turn").click()


def mark_count(browser, name):
    text = browser.find_element(By.ID, "cdsp-mark-count-" + name).text
    return int(re.search(r"\((\d+)\)", text).group(1))


def choose_edit(browser, name, **values):
    Select(browser.find_element(By.ID, "cdsp-edit")).select_by_value(name)
    for key, value in values.items():
        field = browser.find_element(By.ID, "cdsp-param-" + key)
        field.clear()
        field.send_keys(str(value))


def download(studio, browser, name):
    link = browser.find_element(By.ID, "cdsp-download-" +
                                name.replace(".", "-", 1))
    with urllib.request.urlopen(link.get_attribute("href")) as response:
        return response.read()


def read_off(path):
    """(vertices, faces) of an OFF file, the digits as written."""
    words = open(path).read().split()
    vertices, faces = int(words[1]), int(words[2])
    numbers = words[4:4 + 3 * vertices]
    rows = words[4 + 3 * vertices:4 + 3 * vertices + 4 * faces]
    return (np.array(numbers, dtype=float).reshape(-1, 3),
            np.array(rows, dtype=int).reshape(-1, 4))


def test_the_form_is_the_edit_table(studio, browser):
    open_studio(browser, studio.url)
    status, table = studio.request("GET", "/api/edits")
    assert status == 200
    menu = Select(browser.find_element(By.ID, "cdsp-edit"))
    assert [o.get_attribute("value") for o in menu.options] == [
        e["name"] for e in table["edits"]]
    for edit in table["edits"]:
        menu.select_by_value(edit["name"])
        inputs = browser.find_elements(By.CSS_SELECTOR, "#cdsp-params input")
        assert [i.get_attribute("id") for i in inputs] == [
            "cdsp-param-" + p for p in edit["parameters"]]
        for name, field in zip(edit["parameters"], inputs):
            parameter = table["parameters"][name]
            shown = field.get_attribute("value")
            if parameter["default"] is None:
                assert shown == ""  # an open bound
            else:
                assert float(shown) == parameter["default"]
            hint = browser.find_element(By.ID, "cdsp-param-help-" + name).text
            assert parameter["accepts"] in hint and parameter["help"] in hint
    assert console_errors(browser) == []


def test_a_brushed_edit_streams_and_equals_cdsp_edit(studio, browser,
                                                      tmp_path):
    open_studio(browser, studio.url)
    choose_edit(browser, "scale", factor=2)
    brush(browser, "region", 40, -60)
    brush(browser, "fixed", -60, 120)
    region, fixed = mark_count(browser, "region"), mark_count(browser, "fixed")
    assert region > 0 and fixed > 0
    browser.find_element(By.ID, "cdsp-run").click()
    seen = set()  # σ plot sizes seen while the solve ran
    deadline = time.time() + TIMEOUT
    while state(browser) != "done" and time.time() < deadline:
        if state(browser) == "running":
            seen.add(int(browser.find_element(
                By.ID, "cdsp-sigma-plot").get_attribute("data-points")))
        time.sleep(0.02)
    assert state(browser) == "done"
    assert len(seen) >= 2, seen  # σ came in while it ran
    WebDriverWait(browser, 60).until(
        lambda d: d.find_elements(By.ID, "cdsp-download-result-ply"))
    report = json.loads(download(studio, browser, "report.json"))
    assert "done" in browser.find_element(By.ID, "cdsp-message").text
    assert f"{report['sigma']:.4f}" in browser.find_element(
        By.ID, "cdsp-message").text
    for name in ("result.off", "region.txt", "fixed.txt"):
        (tmp_path / name).write_bytes(download(studio, browser, name))
    assert len((tmp_path / "region.txt").read_text().split()) == region
    assert len((tmp_path / "fixed.txt").read_text().split()) == fixed
    screenshot(browser, "studio.png")

    subprocess.run(
        [program("CDSP_EDIT"), "--input=" + mesh("elephant.off"), "--op=scale",
         "--factor=2", "--region_vertices=" + str(tmp_path / "region.txt"),
         "--fix_vertices=" + str(tmp_path / "fixed.txt"),
         "--output=" + str(tmp_path / "edit.off"),
         "--report=" + str(tmp_path / "edit.json"), "--quiet"], check=True)
    expected = json.loads((tmp_path / "edit.json").read_text())
    assert report["sigma"] == expected["sigma"]
    assert report["fixed_vertices"] == expected["fixed_vertices"] == fixed
    studio_vertices, studio_faces = read_off(tmp_path / "result.off")
    edit_vertices, edit_faces = read_off(tmp_path / "edit.off")
    assert np.array_equal(studio_faces, edit_faces)
    assert np.max(np.abs(studio_vertices - edit_vertices)) <= 1e-12
    moved = np.max(np.abs(studio_vertices - read_off(mesh("elephant.off"))[0]))
    assert moved > 1e-3  # the comparison is of an edit that did something
    # The result becomes the next edit's input.
    browser.find_element(By.ID, "cdsp-keep").click()
    WebDriverWait(browser, 60).until(lambda d: "elephant_1" in d.find_element(
        By.ID, "cdsp-input-name").text)
    WebDriverWait(browser, 60).until(lambda d: state(d) == "idle")
    layouts = Select(browser.find_element(By.ID, "cdsp-layout")).options
    assert [o.get_attribute("value") for o in layouts] == ["before"]
    assert console_errors(browser) == []


def test_an_upload_a_stop_midway_and_a_second_tab(studio, browser):
    open_studio(browser, studio.url)
    browser.find_element(By.ID, "cdsp-upload").send_keys(mesh("bear.off"))
    WebDriverWait(browser, 120).until(lambda d: "bear" in d.find_element(
        By.ID, "cdsp-input-name").text)
    choose_edit(browser, "scale", factor=1.5)
    browser.find_element(By.ID, "cdsp-run").click()
    first = browser.current_window_handle
    WebDriverWait(browser, TIMEOUT).until(lambda d: int(d.find_element(
        By.ID, "cdsp-sigma-plot").get_attribute("data-points")) >= 1)
    # Another tab sees the running solve, and may not start another.
    browser.switch_to.new_window("tab")
    open_studio(browser, studio.url)
    WebDriverWait(browser, 60).until(lambda d: state(d) == "running")
    assert "bear" in browser.find_element(By.ID, "cdsp-input-name").text
    assert browser.find_element(By.ID, "cdsp-run").get_attribute("disabled")
    status, answer = studio.post("/api/solve", json.dumps({"op": "negate"}))
    assert status == 409 and "running" in answer["error"]
    browser.switch_to.window(first)
    browser.find_element(By.ID, "cdsp-stop").click()
    WebDriverWait(browser, TIMEOUT).until(lambda d: state(d) == "stopped")
    report = json.loads(download(studio, browser, "report.json"))
    assert report["interrupted"] is True
    assert 1 <= report["outer_iterations"] < 12  # the full solve takes 12
    assert report["vertices"] == 13826
    assert "stopped" in browser.find_element(By.ID, "cdsp-message").text
    browser.switch_to.window(browser.window_handles[-1])
    WebDriverWait(browser, 60).until(lambda d: state(d) == "stopped")
    browser.close()
    browser.switch_to.window(first)
    assert console_errors(browser) == []


def keeps_serving(server):
    status, table = server.request("GET", "/api/edits")
    return status == 200 and table["edits"][0]["name"] == "scale"


def test_hostile_requests_get_clear_refusals_and_the_server_keeps_serving(
        tmp_path):
    server = Server("--input=" + mesh("blobby.off"), "--max_upload_mb=1")
    try:
        big = b"OFF\n" + b"0 0 0\n" * 400000
        cases = [
            (server.post("/api/input?name=big.off", big,
                         **{"Content-Type": "application/octet-stream"}),
             413, "limit of 1 MB"),
            (server.post("/api/solve", "{\"op\": \"scale\", "), 400,
             "malformed"),
            (server.post("/api/input?name=../../etc/passwd.off",
                         open(mesh("blobby.off"), "rb").read(),
                         **{"Content-Type": "application/octet-stream"}),
             400, "plain name"),
            (server.post("/api/input?name=notes.txt", b"hello",
                         **{"Content-Type": "application/octet-stream"}),
             422, ".txt"),
            (server.post("/api/input?name=broken.off", b"OFF\n3 1 0\n0 0\n",
                         **{"Content-Type": "application/octet-stream"}),
             422, "broken.off"),
            (server.post("/api/solve", json.dumps({"op": "melt"})), 400,
             "not 'melt'"),
            (server.post("/api/solve",
                         json.dumps({"op": "bilateral", "spatial_sigma": -1})),
             400, "spatial_sigma"),
            (server.post("/api/solve",
                         json.dumps({"op": "scale", "region": [5, 99999]})),
             400, "99999"),
            (server.post("/api/solve", json.dumps([1, 2])), 400, "object"),
            (server.request("POST", "/api/solve",
                            json.dumps({"op": "negate"})), 403, "X-Cdsp"),
            (server.request("GET", "/", headers={"Host": "attacker.example"}),
             403, "127.0.0.1"),
            (server.request("GET", "/download/../../etc/passwd"), 404, ""),
            (server.request("GET", "/api/nothing"), 404, "no such page"),
            (server.request("PUT", "/api/solve", "{}"), 405, "GET and POST"),
            (server.post("/api/stop", "{}"), 409, "no solve"),
            (server.request("GET", "/api/result"), 404, "no result"),
        ]
        for (status, answer), expected, words in cases:
            assert status == expected, (status, answer)
            if isinstance(answer, dict):
                assert words in answer["error"], answer
            assert keeps_serving(server)
        with socket.create_connection(("127.0.0.1", server.port)) as raw:
            raw.sendall(b"\x00\x01garbage\r\n\r\n")
            assert raw.recv(100).startswith(b"HTTP/1.1 400")
        assert keeps_serving(server)
    finally:
        assert server.stop() == 128 + signal.SIGINT


def listening_addresses(port):
    """The IPv4 addresses listening on `port` (/proc/net/tcp)."""
    addresses = []
    with open("/proc/net/tcp") as table:
        for line in table.readlines()[1:]:
            local, state = line.split()[1], line.split()[3]
            address, local_port = local.split(":")
            if state == "0A" and int(local_port, 16) == port:
                addresses.append(socket.inet_ntoa(
                    bytes.fromhex(address)[::-1]))
    return addresses


def test_the_studio_listens_on_loopback_only_by_default():
    server = Server("--input=" + mesh("blobby.off"))
    try:
        assert listening_addresses(server.port) == ["127.0.0.1"]
    finally:
        server.stop()
