#!/usr/bin/python3
"""Opens a tauguard-sim report page (DIR/index.html) in a real headless browser, Debian's
Chromium through its WebDriver, and checks what a reader relies on:

- every image on the page has loaded (the browser decoded it: naturalWidth > 0), and there is
  at least one;
- the results table (id results-1) has one row per family of DIR/<scene>_summary.csv, in its
  order, with the same detected counts and false alarms;
- with a reference section, its table (id reference-1) has a row per compared family;
- every relative link points at a file that exists beside the page.

Saves a screenshot of the whole page. Exit status 0 when every check holds, 1 otherwise (each
failure is printed), 2 on a bad command line.
"""
import argparse
import base64
import csv
import os
import sys
import tempfile
import urllib.parse

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By


def browser(profile_dir):
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    # As root in a container Chromium needs --no-sandbox; the network flags keep it from
    # calling out (this machine's network is closed, and a test must not depend on it).
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", "--window-size=1450,1000", "--user-data-dir=" + profile_dir):
        options.add_argument(flag)
    return webdriver.Chrome(service=Service(executable_path="/usr/bin/chromedriver"), options=options)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("page", help="the report page, DIR/index.html")
    parser.add_argument("--summary", required=True, help="the run's DIR/<scene>_summary.csv")
    parser.add_argument("--screenshot", required=True, help="where to save the whole page as PNG")
    args = parser.parse_args()
    page = os.path.abspath(args.page)
    if not os.path.isfile(page):
        print(f"check_report: no page {page}", file=sys.stderr)
        return 2
    with open(args.summary, newline="") as f:
        summary = list(csv.DictReader(f))

    failures = []
    with tempfile.TemporaryDirectory() as profile:
        driver = browser(profile)
        try:
            driver.get("file://" + page)
            images = driver.find_elements(By.TAG_NAME, "img")
            if not images:
                failures.append("the page has no image")
            loaded = 0
            for img in images:
                if driver.execute_script("return arguments[0].complete && arguments[0].naturalWidth > 0;", img):
                    loaded += 1
                else:
                    failures.append(f"image {img.get_attribute('src')} did not load")
            print(f"check_report: {len(images)} images, {loaded} loaded")

            rows = driver.find_elements(By.CSS_SELECTOR, "#results-1 tbody tr")
            cells = [[td.text for td in r.find_elements(By.TAG_NAME, "td")] for r in rows]
            families = [r["family"] for r in summary]
            if [c[0] for c in cells] != families:
                failures.append(f"results table rows {[c[0] for c in cells]} are not the summary's families {families}")
            else:
                header = [th.text for th in driver.find_elements(By.CSS_SELECTOR, "#results-1 thead th")]
                col = {name: header.index(name) for name in ("detected", "false alarms") if name in header}
                for c, s in zip(cells, summary):
                    want = f"{s['detected']} of {s['collisions']}"
                    if "detected" not in col or c[col["detected"]] != want:
                        failures.append(f"{s['family']}: detected shows {c[col['detected']] if 'detected' in col else '?'}, the summary says {want}")
                    if "false alarms" not in col or c[col["false alarms"]] != s["false_alarms"]:
                        failures.append(f"{s['family']}: false alarms differ from the summary's {s['false_alarms']}")
            print(f"check_report: results table, {len(rows)} rows: {', '.join(c[0] for c in cells)}")

            if driver.find_elements(By.ID, "reference"):
                ref_rows = driver.find_elements(By.CSS_SELECTOR, "#reference-1 tbody tr")
                if not ref_rows:
                    failures.append("the reference section has no table rows")
                for r in ref_rows:
                    name = r.find_elements(By.TAG_NAME, "td")[0].text
                    if name not in families:
                        failures.append(f"reference table row '{name}' is not a family of this run")
                print(f"check_report: reference table, {len(ref_rows)} rows")

            base = os.path.dirname(page)
            links = [a.get_attribute("href") for a in driver.find_elements(By.TAG_NAME, "a")]
            for href in links:
                url = urllib.parse.urlparse(href)
                if url.scheme != "file" or url.fragment and url.path == urllib.parse.urlparse(driver.current_url).path:
                    continue
                path = urllib.parse.unquote(url.path)
                if not os.path.isfile(path):
                    failures.append(f"link {href} points at no file")
                elif os.path.dirname(path) != base:
                    failures.append(f"link {href} leaves the results directory")

            height = driver.execute_script("return document.documentElement.scrollHeight;")
            shot = driver.execute_cdp_cmd("Page.captureScreenshot", {
                "format": "png", "captureBeyondViewport": True,
                "clip": {"x": 0, "y": 0, "width": 1450, "height": height, "scale": 1}})
            with open(args.screenshot, "wb") as f:
                f.write(base64.b64decode(shot["data"]))
            print(f"check_report: screenshot {args.screenshot} (1450 x {height})")
        finally:
            driver.quit()

    for f in failures:
        print(f"check_report: FAIL: {f}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
