#!/usr/bin/python3
"""The HTML report in a real browser: headless Chromium (Debian's chromium and chromium-driver,
driven by python3-selenium) loads report.html from a file:// URL.

Fails on any console message of level SEVERE (console.error, an uncaught exception, a failed
load); checks that the front has one point per converged alpha of pareto.csv, that clicking a
saved point selects that solution, that playing moves the container and the slider; keeps a
screenshot. Exit 0: passed; 1: failed; 77: skipped (no chromium or no selenium), which ctest
reports as skipped (SKIP_RETURN_CODE).

usage: report_in_browser.py REPORT_DIR SCREENSHOT.png
"""
import csv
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
    report_dir, screenshot = sys.argv[1], sys.argv[2]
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

    page = os.path.abspath(os.path.join(report_dir, "report.html"))
    with open(os.path.join(report_dir, "pareto.csv"), newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "converged"]
    saved = sorted(d for d in os.listdir(report_dir) if d.startswith("alpha-"))

    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--window-size=1200,2200", "--allow-file-access-from-files"]:
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(executable_path=driver_path), options=options)
    failures = []

    def check(condition, message):
        if not condition:
            failures.append(message)
            print("FAIL: " + message)
        else:
            print("ok: " + message)

    try:
        driver.get("file://" + page)
        time.sleep(0.3)
        points = driver.find_elements(By.CSS_SELECTOR, "circle.front-point")
        check(len(points) == len(rows),
              "the front has %d points, pareto.csv %d converged alphas" % (len(points), len(rows)))
        drawn_alphas = sorted(float(p.get_attribute("data-alpha")) for p in points)
        check(drawn_alphas == sorted(float(r["alpha"]) for r in rows),
              "the front's points are pareto.csv's alphas: %s" % drawn_alphas)
        saved_points = driver.find_elements(By.CSS_SELECTOR, "circle.front-point.saved")
        check(len(saved_points) == len(saved),
              "%d saved points for the %d alpha-*/ folders" % (len(saved_points), len(saved)))

        # Hover shows the point's numbers.
        from selenium.webdriver.common.action_chains import ActionChains
        ActionChains(driver).move_to_element(saved_points[0]).perform()
        tip = driver.find_element(By.ID, "tooltip")
        check(tip.is_displayed() and "alpha = " in tip.text and " s" in tip.text,
              "hovering a point shows its alpha, time and energy: %r" % tip.text)

        # Clicking the first saved point selects its solution.
        saved_points[0].click()
        heading = driver.find_element(By.ID, "solution-heading").text
        first_alpha = float(saved_points[0].get_attribute("data-alpha"))
        check(heading.startswith("Solution at alpha = %g" % first_alpha),
              "clicking alpha %g selects it: %r" % (first_alpha, heading))
        check("selected" in saved_points[0].get_attribute("class"), "the clicked point is marked")
        charts = driver.find_elements(By.CSS_SELECTOR, "#charts svg polyline.series")
        check(len(charts) >= 10, "the charts draw their series (%d lines)" % len(charts))

        container = driver.find_element(By.ID, "container")
        slider = driver.find_element(By.ID, "time")
        before = (container.get_attribute("transform"), slider.get_attribute("value"))
        driver.find_element(By.ID, "play").click()
        time.sleep(1.0)
        during = (container.get_attribute("transform"), slider.get_attribute("value"))
        check(during[0] != before[0], "playing moves the container: %s -> %s" % (before[0], during[0]))
        check(int(during[1]) > int(before[1]), "the slider moves: %s -> %s" % (before[1], during[1]))
        driver.find_element(By.ID, "play").click()  # pause
        paused = container.get_attribute("transform")
        time.sleep(0.3)
        check(container.get_attribute("transform") == paused, "pause stops the container")

        # The x_p axis redraws the charts without error.
        from selenium.webdriver.support.ui import Select
        Select(driver.find_element(By.ID, "axis")).select_by_value("x_p")
        check(len(driver.find_elements(By.CSS_SELECTOR, "#charts svg")) >= 5,
              "the charts against x_p are drawn")
        check(driver.find_element(By.ID, "verdict").text.strip() != "", "the verdict is shown")

        os.makedirs(os.path.dirname(os.path.abspath(screenshot)), exist_ok=True)
        check(driver.save_screenshot(screenshot), "screenshot saved to " + screenshot)

        for entry in driver.get_log("browser"):
            print("browser console: %s %s" % (entry["level"], entry["message"]))
            if entry["level"] == "SEVERE":
                failures.append("console: " + entry["message"])
    finally:
        driver.quit()
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all browser checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
