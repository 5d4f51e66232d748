#!/usr/bin/env python3
"""The web page and /docs in a real browser: Debian's Chromium, headless, driven through
its chromedriver by Selenium.

Usage: browser.py BASE_URL --token TOKEN --screenshots DIR

It seeds a robot of its own through the API (two gentle primitives, every recording
simulated once, two simulated trials, an evaluation) and one of uploaded recordings with a
sequence that falls, then, in the browser:
  1. the robots page sends it to the login form; the token logs it in;
  2. the robot's page shows the coverage matrix, cell for cell what GET .../coverage says;
     its Fig. 3 image has loaded; its script follows the job stream;
  3. a job queued through the API after the page loaded appears on the page and is seen to
     finish, without a reload;
  4. so does an experiment posted then, whose row ends with the report's headline;
  5. the prediction form gives what POST .../predictions says (the verdict and p_fall), with
     its Fig. 2 loaded, for a sequence that stands and one that falls, which shows where and
     whose repairs link leads to the list POST .../repairs answers;
  6. /docs renders the contract (Swagger UI lists every operation), fetching nothing from
     elsewhere.
Screenshots of the robot page, the two predictions and /docs go to DIR (a CI artifact).

Chromium and chromedriver come from Debian (`apt-get install chromium chromium-driver`);
CHROMIUM and CHROMEDRIVER override their paths.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from urllib.parse import urlsplit

import httpx
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import WebDriverWait

ROBOT = "browser-nao"
RISKY = "browser-risky"
PRIMITIVES = {
    "RaiseLeft": {"LShoulderPitch": 0.9, "LShoulderRoll": 0.4},
    "RaiseRight": {"RShoulderPitch": 0.9, "HeadYaw": 0.3},
}
WAIT_S = 120


def seed(api: httpx.Client) -> None:
    """The robot, its recordings and trials, simulated, and an evaluation."""
    api.delete(f"/v1/robots/{ROBOT}")  # a rerun against the same server starts afresh
    api.post("/v1/robots", json={"name": ROBOT, "model": "nao-h25", "sample_rate_hz": 100}).raise_for_status()
    for name, joints in PRIMITIVES.items():
        body = {"name": name, "labels": [name.lower()], "keyframes": [{"duration_s": 0.3, "joints": joints}]}
        api.post(f"/v1/robots/{ROBOT}/primitives", json=body).raise_for_status()
    jobs = api.post(f"/v1/robots/{ROBOT}/simulations", json={"fill": "missing", "iterations": 1, "seed": 11})
    jobs.raise_for_status()
    ids = [job["id"] for job in jobs.json()["jobs"]]
    for sequence in (["RaiseLeft", "RaiseRight"], ["RaiseRight", "RaiseLeft"]):
        queued = api.post(f"/v1/robots/{ROBOT}/simulations", json={"kind": "sequence", "sequence": sequence, "seed": 3})
        queued.raise_for_status()
        ids += [job["id"] for job in queued.json()["jobs"]]
    for job in ids:
        wait_for_job(api, job)
    api.post(f"/v1/robots/{ROBOT}/evaluations",
             json={"inertial_multipliers": [0, 50, 90]}).raise_for_status()


def seed_risky(api: httpx.Client) -> None:
    """A robot of uploaded recordings whose Calm then Lean falls in Lean and Calm then Steady
    stands: the prediction page's repairs."""
    api.delete(f"/v1/robots/{RISKY}")
    api.post("/v1/robots", json={"name": RISKY, "model": "nao-h25", "sample_rate_hz": 100}).raise_for_status()
    labels = {"Calm": "calm", "Lean": "move", "Steady": "move"}
    for name, label in labels.items():
        api.post(f"/v1/robots/{RISKY}/primitives", json={"name": name, "labels": [label]}).raise_for_status()

    def record(key: dict[str, str], lean: float, samples: int) -> None:
        angles = [lean * i / samples for i in range(samples)]
        api.post(f"/v1/robots/{RISKY}/recordings",
                 json={**key, "angle_x": angles, "angle_y": angles}).raise_for_status()

    for name in labels:
        for kind in ("single", "start_single"):
            record({"kind": kind, "primitive": name}, 1.5 if name == "Lean" else 0.05, 50)
    for move in ("Lean", "Steady"):
        for pair in (("Calm", move), (move, "Calm")):
            record({"kind": "interpolation", "from": pair[0], "to": pair[1]}, 0.02, 30)


def check_prediction(driver: webdriver.Chrome, api: httpx.Client, robot: str,
                     sequence: list[str]) -> tuple[str, str]:
    """Predicts through the page's form; checks the verdict, p_fall and Fig. 2 against the API,
    and for a falling sequence where it falls and that its repairs link leads to the repairs
    the API lists. Answers the verdict and a summary."""
    wait = WebDriverWait(driver, 30)
    field = driver.find_element(By.CSS_SELECTOR, "form.predict input[name=sequence]")
    field.clear()
    field.send_keys(",".join(sequence))
    driver.find_element(By.CSS_SELECTOR, "form.predict button").click()
    wait.until(lambda d: d.find_elements(By.ID, "prediction"))
    predicted = api.post(f"/v1/robots/{robot}/predictions", json={"sequences": [sequence]}).json()
    result = predicted["results"][0]
    verdict = driver.find_element(By.CSS_SELECTOR, "#prediction .verdict").text
    falls = result["falls"]
    assert verdict.startswith("Predicted to fall" if falls else "Predicted to stand"), (verdict, predicted)
    risk = driver.find_element(By.CSS_SELECTOR, "#prediction .risk")
    assert float(risk.get_attribute("data-p-fall")) == result["p_fall"], (risk.get_attribute("outerHTML"), result)
    assert risk.value_of_css_property("background-color") not in ("", "rgba(0, 0, 0, 0)"), "p_fall has its colour"
    wait.until(lambda d: loaded(d, "fig2"))
    shown = f"p_fall {result['p_fall']:.3g}"
    if not falls:
        assert not driver.find_elements(By.ID, "repairs"), "no repairs for a standing sequence"
        return verdict, f"{shown}, no repairs sought"
    segment = driver.find_element(By.CSS_SELECTOR, "#prediction .unsafe-segment")
    assert segment.get_attribute("data-index") == str(result["first_unsafe_segment"]["index"]), result
    repairs = api.post(f"/v1/robots/{robot}/repairs", json={"sequence": sequence, "order": "any"}).json()
    driver.find_element(By.CSS_SELECTOR, "#prediction a.repairs-link").click()
    wait.until(lambda d: urlsplit(d.current_url).fragment == "repairs")
    listed = driver.execute_script(
        "return [...document.querySelectorAll('#repairs tr[data-sequence]')]"
        ".map(r => [r.dataset.sequence, Number(r.dataset.pFall)])")
    assert listed, repairs
    assert listed == [[",".join(r["sequence"]), r["p_fall"]] for r in repairs["repairs"]], (listed, repairs)
    return verdict, f"{shown}, first unsafe in {result['first_unsafe_segment']['name']}, {len(listed)} repairs"


def wait_for_job(api: httpx.Client, job: int) -> None:
    deadline = time.monotonic() + WAIT_S
    while time.monotonic() < deadline:
        state = api.get(f"/v1/jobs/{job}", params={"wait": 20}, timeout=40).json()
        if state["status"] in ("succeeded", "failed", "cancelled"):
            assert state["status"] == "succeeded", state
            return
    raise AssertionError(f"job {job} did not end within {WAIT_S} s")


def browser() -> webdriver.Chrome:
    options = webdriver.ChromeOptions()
    options.binary_location = os.environ.get("CHROMIUM", "/usr/bin/chromium")
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--disable-quic", "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--window-size=1300,2200"):
        options.add_argument(flag)
    service = Service(executable_path=os.environ.get("CHROMEDRIVER", "/usr/bin/chromedriver"))
    return webdriver.Chrome(options=options, service=service)


def loaded(driver: webdriver.Chrome, image_id: str) -> bool:
    """Whether the image has loaded and decoded (a broken image has no natural width)."""
    return driver.execute_script(
        "const i = document.getElementById(arguments[0]); return !!i && i.complete && i.naturalWidth > 0;",
        image_id)


def row_status(driver: webdriver.Chrome, row: str) -> str | None:
    """The status of a job's or experiment's row on the page, None while there is none."""
    return driver.execute_script(
        "const row = document.getElementById(arguments[0]); return row && row.dataset.status;", row)


def resources_elsewhere(driver: webdriver.Chrome, base_url: str) -> list[str]:
    origin = urlsplit(base_url)
    names = driver.execute_script("return performance.getEntriesByType('resource').map(e => e.name)")
    return [n for n in names if (urlsplit(n).scheme, urlsplit(n).netloc) != (origin.scheme, origin.netloc)]


def cell_state(count: int, queued: bool) -> str:
    return "recorded" if count > 0 else ("queued" if queued else "missing")


def check_coverage(driver: webdriver.Chrome, api: httpx.Client) -> None:
    coverage = api.get(f"/v1/robots/{ROBOT}/coverage").json()
    expected = {}
    for p in coverage["primitives"]:
        expected[f"single_{p['name']}"] = p["single"]
        expected[f"startSingle_{p['name']}"] = p["start_single"]
    for pair in coverage["interpolations"]:
        expected[f"interpolation_{{{pair['from']},{pair['to']}}}"] = pair["interpolation"]
    # Read in one script: the page's script may swap the section in between two reads.
    shown = {key: (state, text) for key, state, text in driver.execute_script(
        "return [...document.querySelectorAll('table.coverage td[data-key]')]"
        ".map(c => [c.dataset.key, c.className, c.textContent.trim()])")}
    n = len(coverage["primitives"])
    assert len(shown) == n * (n + 1) == len(expected), (shown, expected)
    for key, count in expected.items():
        assert shown[key] == (cell_state(count, False), str(count) if count else "missing"), (key, shown[key], count)


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("base_url")
    parser.add_argument("--token", required=True)
    parser.add_argument("--screenshots", type=Path, required=True)
    args = parser.parse_args()
    args.screenshots.mkdir(parents=True, exist_ok=True)
    base = args.base_url.rstrip("/")
    api = httpx.Client(base_url=base, headers={"Authorization": f"Bearer {args.token}"}, timeout=30)
    started = time.monotonic()
    seed(api)
    seed_risky(api)
    print(f"seeded {ROBOT} and {RISKY} in {time.monotonic() - started:.1f} s")

    driver = browser()
    wait = WebDriverWait(driver, 30)
    try:
        print(f"browser: {driver.capabilities['browserName']} {driver.capabilities['browserVersion']}")
        # 1. The login form, and back to the page asked for.
        driver.get(f"{base}/robots/{ROBOT}")
        assert urlsplit(driver.current_url).path == "/login", driver.current_url
        driver.find_element(By.NAME, "token").send_keys("not the token")
        driver.find_element(By.CSS_SELECTOR, "form.login button").click()
        wait.until(lambda d: "not this service's token" in d.page_source)
        driver.find_element(By.NAME, "token").send_keys(args.token)
        driver.find_element(By.CSS_SELECTOR, "form.login button").click()
        wait.until(lambda d: urlsplit(d.current_url).path == f"/robots/{ROBOT}")
        print("1. login: a wrong token is refused, the token leads back to the robot's page")

        # 2. The coverage matrix, Fig. 3, the live stream.
        check_coverage(driver, api)
        wait.until(lambda d: loaded(d, "fig3"))
        wait.until(lambda d: d.execute_script(
            "return document.getElementById('live-status').textContent").startswith("Live:"))
        assert not resources_elsewhere(driver, base), resources_elsewhere(driver, base)
        print("2. robot page: coverage matrix equals GET coverage, Fig. 3 loaded, job stream open")

        # 3. A job queued now shows up and ends on the page by itself.
        queued = api.post(f"/v1/robots/{ROBOT}/simulations",
                          json={"kind": "single", "primitive": "RaiseLeft", "iterations": 2, "seed": 5})
        queued.raise_for_status()
        job = queued.json()["jobs"][0]["id"]
        wait.until(lambda d: row_status(d, f"job-{job}"))
        WebDriverWait(driver, WAIT_S).until(lambda d: row_status(d, f"job-{job}") == "succeeded")
        # One fetch swapped in the jobs and the coverage: single_RaiseLeft now counts 3.
        check_coverage(driver, api)
        assert driver.execute_script(
            "return document.querySelector('td[data-key=\"single_RaiseLeft\"]').textContent") == "3"
        print(f"3. live: job {job}, queued after the page loaded, appeared and finished on it")

        # 4. An experiment posted now runs to its end on the page, with what it found.
        posted = api.post(f"/v1/robots/{ROBOT}/experiments", json={"iterations": 1, "runs": 2, "seed": 1})
        posted.raise_for_status()
        experiment = posted.json()["id"]
        WebDriverWait(driver, WAIT_S).until(
            lambda d: row_status(d, f"experiment-{experiment}") in ("succeeded", "failed", "cancelled"))
        ended = api.get(f"/v1/robots/{ROBOT}/experiments/{experiment}").json()
        assert ended["status"] == "succeeded", ended
        found = driver.execute_script(
            "return document.getElementById(arguments[0]).textContent", f"experiment-{experiment}")
        report = ended["report"]
        headline = f"{report['falling_sequences']} of {len(report['sequences'])} sequences fell"
        assert headline in found, (headline, found)
        driver.save_screenshot(str(args.screenshots / "robot.png"))
        print(f"4. experiment {experiment}: followed to its end on the page ({headline})")

        # 5. The prediction form, and Fig. 2: a sequence that stands, then one that falls.
        verdict, shown = check_prediction(driver, api, ROBOT, ["RaiseLeft", "RaiseRight"])
        driver.save_screenshot(str(args.screenshots / "prediction.png"))
        print(f"5. prediction page: {verdict!r}, {shown}, as the API says; Fig. 2 loaded")
        driver.get(f"{base}/robots/{RISKY}")
        verdict, shown = check_prediction(driver, api, RISKY, ["Calm", "Lean"])
        driver.save_screenshot(str(args.screenshots / "repairs.png"))
        print(f"   and {verdict!r}, {shown}, as the API says")

        # 6. The API reference, offline.
        driver.get(f"{base}/docs")
        operations = api.get("/openapi.yaml").text.count("operationId:")
        WebDriverWait(driver, 60).until(
            lambda d: len(d.find_elements(By.CSS_SELECTOR, ".opblock")) == operations)
        title = driver.find_element(By.CSS_SELECTOR, ".info .title").text
        assert title.startswith("ProFeaSM"), title
        assert not resources_elsewhere(driver, base), resources_elsewhere(driver, base)
        driver.save_screenshot(str(args.screenshots / "docs.png"))
        print(f"6. /docs: {title!r} with its {operations} operations, nothing fetched from elsewhere")
    except Exception:
        driver.save_screenshot(str(args.screenshots / "failure.png"))
        print(f"the browser was at {driver.current_url}; screenshot failure.png", file=sys.stderr)
        raise
    finally:
        driver.quit()
    print(f"browser: passed in {time.monotonic() - started:.1f} s; screenshots in {args.screenshots}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
