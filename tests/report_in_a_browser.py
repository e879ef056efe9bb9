#!/usr/bin/env python3
"""The HTML report in a real browser: headless Chromium renders it to a screenshot, which must
show the inlined pictures (the bunny's color over thousands of pixels), not broken links.

usage: report_in_a_browser.py CHROMIUM REPORT.html WORK_DIR"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pngtools  # noqa: E402

chromium, report, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
shot = os.path.join(work, "report.png")
# As root, with no network: the flags that keep Chromium from its background connections.
command = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
           "--no-first-run", "--disable-background-networking", "--disable-component-update",
           "--disable-sync", "--hide-scrollbars", "--user-data-dir=" + os.path.join(work, "profile"),
           "--window-size=1300,1400", "--screenshot=" + shot, "file://" + os.path.abspath(report)]
subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120)
if not os.path.isfile(shot):
    print("FAILED: Chromium wrote no screenshot")
    sys.exit(1)
width, height, rows = pngtools.decode(shot)
# The bunny's beige (its diffuse color 0.85, 0.78, 0.62, lit) and the failing tests' red mark.
beige = sum(1 for row in rows for x in range(0, 3 * width, 3)
            if row[x] > 150 and row[x + 1] > 130 and 60 < row[x + 2] < row[x] - 30)
red = sum(1 for row in rows for x in range(0, 3 * width, 3)
          if row[x] > 200 and row[x + 1] < 140 and row[x + 2] < 140)
print("screenshot %dx%d: %d pixels of the bunny's color, %d of the failure red" % (
    width, height, beige, red))
ok = beige > 5000 and red > 20
print("0 failed" if ok else "FAILED: the report's pictures or its failures do not show")
sys.exit(0 if ok else 1)
