#!/usr/bin/python3
"""The HTML report in a real browser: headless Chromium (Debian's chromium and chromium-driver,
driven by python3-selenium) loads report.html from a file:// URL.

Fails on any console message of level SEVERE (console.error, an uncaught exception, a failed
load). A sweep's page: one front point per converged alpha of pareto.csv, one ringed point per
alpha-*/ folder, hover shows the numbers, clicking a ringed point selects that solution. A
solve's or a sweep's: the charts are drawn, playing moves the container and the slider, pause
stops them. A plan's: one point per complete alpha of plan.json and its legs tabulated. Keeps a
screenshot. Exit 0: passed; 1: failed; 77: skipped (no chromium or no selenium), which ctest
reports as skipped (SKIP_RETURN_CODE).

usage: report_in_browser.py REPORT_DIR=SCREENSHOT.png ...  (one browser for every page)
"""
import csv
import json
import os
import shutil
import sys
import time

SKIP = 77


def find_program(names):
    for name in names:
        path = shutil.which(name)
        if path:
            return path
    return None


def main():
    pages = [arg.split("=", 1) for arg in sys.argv[1:]]
    chromium = find_program(["chromium", "chromium-browser"])
    driver_path = find_program(["chromedriver"]) or (
        "/usr/bin/chromedriver" if os.path.exists("/usr/bin/chromedriver") else None)
    if chromium is None or driver_path is None:
        print("SKIPPED: no chromium or chromedriver on PATH (Debian: apt-get install chromium "
              "chromium-driver; scripts/install-deps.sh does)")
        return SKIP
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
        from selenium.webdriver.common.by import By
    except ImportError:
        print("SKIPPED: python3-selenium is not installed (scripts/install-deps.sh installs it)")
        return SKIP

    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.support.ui import Select

    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--window-size=1200,2200"]:
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(executable_path=driver_path), options=options)
    failures = []

    def check(condition, message):
        print(("ok: " if condition else "FAIL: ") + message)
        if not condition:
            failures.append(message)

    def check_front(alphas, saved_count):
        points = driver.find_elements(By.CSS_SELECTOR, "circle.front-point")
        check(len(points) == len(alphas),
              "the front has %d points for %d alphas in the files" % (len(points), len(alphas)))
        drawn = sorted(float(p.get_attribute("data-alpha")) for p in points)
        check(drawn == sorted(alphas), "the front's points are the files' alphas: %s" % drawn)
        saved_points = driver.find_elements(By.CSS_SELECTOR, "circle.front-point.saved")
        check(len(saved_points) == saved_count,
              "%d saved points for %d saved solutions" % (len(saved_points), saved_count))
        if points:
            ActionChains(driver).move_to_element(points[0]).perform()
            tip = driver.find_element(By.ID, "tooltip")
            check(tip.is_displayed() and "alpha = " in tip.text,
                  "hovering a point shows its numbers: %r" % tip.text)
        return points, saved_points

    def check_animation():
        charts = driver.find_elements(By.CSS_SELECTOR, "#charts svg polyline.series")
        check(len(charts) >= 10, "the charts draw their series (%d lines)" % len(charts))
        check(driver.find_element(By.ID, "verdict").text.strip() != "", "the verdict is shown")
        container = driver.find_element(By.ID, "container")
        slider = driver.find_element(By.ID, "time")
        Select(driver.find_element(By.ID, "speed")).select_by_value("0.5")  # slow: still playing when paused
        before = (container.get_attribute("transform"), slider.get_attribute("value"))
        driver.find_element(By.ID, "play").click()
        time.sleep(0.6)
        during = (container.get_attribute("transform"), slider.get_attribute("value"))
        check(during[0] != before[0],
              "playing moves the container: %s -> %s" % (before[0], during[0]))
        check(int(during[1]) > int(before[1]), "the slider moves: %s -> %s" % (before[1], during[1]))
        play = driver.find_element(By.ID, "play")
        check(play.text == "Pause", "while playing the button offers Pause: %r" % play.text)
        play.click()
        paused = container.get_attribute("transform")
        time.sleep(0.3)
        after = container.get_attribute("transform")
        check(after == paused, "pause stops the container: %s, then %s" % (paused, after))
        Select(driver.find_element(By.ID, "axis")).select_by_value("x_p")
        check(len(driver.find_elements(By.CSS_SELECTOR, "#charts svg")) >= 5,
              "the charts against x_p are drawn")

    def check_page(report_dir, screenshot):
        print("== " + report_dir)
        driver.get("file://" + os.path.abspath(os.path.join(report_dir, "report.html")))
        time.sleep(0.3)
        if os.path.exists(os.path.join(report_dir, "plan.json")):
            with open(os.path.join(report_dir, "plan.json")) as f:
                plan = json.load(f)
            complete = [t["alpha"] for t in plan["totals"] if t["complete"]]
            points, _ = check_front(complete, 0)
            rows = driver.find_elements(By.CSS_SELECTOR, "#legs tbody tr")
            first = [leg for leg in plan["legs"] if leg["alpha"] == complete[0]] if complete else []
            check(len(rows) == len(first),
                  "the legs' table has %d rows for %d legs" % (len(rows), len(first)))
        elif os.path.exists(os.path.join(report_dir, "pareto.csv")):
            with open(os.path.join(report_dir, "pareto.csv"), newline="") as f:
                converged = [float(r["alpha"]) for r in csv.DictReader(f)
                             if r["status"] == "converged"]
            saved = [d for d in os.listdir(report_dir) if d.startswith("alpha-")]
            points, saved_points = check_front(converged, len(saved))
            if saved_points:
                saved_points[0].click()
                heading = driver.find_element(By.ID, "solution-heading").text
                alpha = float(saved_points[0].get_attribute("data-alpha"))
                check(heading.startswith("Solution at alpha = %g" % alpha),
                      "clicking alpha %g selects its solution: %r" % (alpha, heading))
                check("selected" in saved_points[0].get_attribute("class"),
                      "the clicked point is marked")
                check_animation()
        else:
            check(not driver.find_elements(By.CSS_SELECTOR, "circle.front-point"),
                  "a solve's page draws no front")
            check_animation()

        os.makedirs(os.path.dirname(os.path.abspath(screenshot)), exist_ok=True)
        check(driver.save_screenshot(screenshot), "screenshot saved to " + screenshot)

        for entry in driver.get_log("browser"):
            print("browser console: %s %s" % (entry["level"], entry["message"]))
            if entry["level"] == "SEVERE":
                failures.append("console: " + entry["message"])

    try:
        for report_dir, screenshot in pages:
            try:
                check_page(report_dir, screenshot)
            except Exception as error:  # an element missing: that page failed, go on
                check(False, "%s: %s" % (report_dir, str(error).splitlines()[0]))
                for entry in driver.get_log("browser"):
                    print("browser console: %s %s" % (entry["level"], entry["message"]))
    finally:
        driver.quit()
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all browser checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
