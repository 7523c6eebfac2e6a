"""The rendered book in a real browser: headless Chromium over every built page.

Run after a book build (``jupyter-book build book/``) with ``pytest browser_tests``;
CI does this after its strict build. The pages are served from ``book/_build/html`` by
a local HTTP server (no network). Skipped, with the reason, only where no Chromium and
ChromeDriver are installed; with ``CLTR_REQUIRE_BROWSER=1`` (as in CI) that is a failure.
"""

from __future__ import annotations

import functools
import http.server
import os
import re
import shutil
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest

from cltr.thesis.scorecard import load_scorecard

ROOT = Path(__file__).resolve().parents[1]
HTML = Path(os.environ.get("CLTR_BOOK_HTML", ROOT / "book" / "_build" / "html"))
SCREENSHOTS = ROOT / "_build" / "screenshots"
SHOTS = {"intro.html": "intro.png", "ch4/hydraulic_actuator.html": "hydraulic_actuator.png",
         "scorecard.html": "scorecard.png"}
BROWSER = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")

if not (BROWSER and DRIVER):
    reason = "no Chromium/ChromeDriver installed (Debian: apt-get install chromium chromium-driver)"
    if os.environ.get("CLTR_REQUIRE_BROWSER"):
        raise RuntimeError(f"CLTR_REQUIRE_BROWSER is set but there is {reason}")
    pytest.skip(reason, allow_module_level=True)

from selenium import webdriver  # noqa: E402  (only where a browser exists)
from selenium.webdriver.chrome.service import Service  # noqa: E402

PAGES = sorted(p.relative_to(HTML).as_posix() for p in HTML.rglob("*.html")
               if not p.relative_to(HTML).parts[0].startswith(("_", "genindex", "search")))


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args: object) -> None:   # the test reports, not the server
        pass


@pytest.fixture(scope="module")
def server() -> Iterator[str]:
    if not (HTML / "index.html").exists():
        pytest.fail(f"no built book at {HTML}: run `jupyter-book build book/` first")
    handler = functools.partial(_QuietHandler, directory=str(HTML))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    httpd.shutdown()


@pytest.fixture(scope="module")
def browser() -> Iterator[webdriver.Chrome]:
    options = webdriver.ChromeOptions()
    options.binary_location = BROWSER
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1280,1600",
                 "--disable-dev-shm-usage"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(DRIVER), options=options)
    driver.set_script_timeout(60)
    yield driver
    driver.quit()


#: Polls (up to 30 s) until the page has loaded, every image has settled and every
#: equation holds a rendered MathJax container, then reports what the checks need.
INSPECT = """
const done = arguments[arguments.length - 1];
const deadline = Date.now() + 30000;
const report = () => {
  const images = [...document.images].filter(i => !(i.complete && i.naturalWidth > 0))
                                      .map(i => i.src);
  const math = [...document.querySelectorAll('.math')];
  const unrendered = math.filter(m => !m.querySelector('mjx-container')).length;
  const errors = document.querySelectorAll('mjx-merror, .MathJax_Error').length;
  return {images, math: math.length, unrendered, errors, text: document.body.innerText};
};
const poll = () => {
  const now = report();
  const settled = document.readyState === 'complete' && now.unrendered === 0
                  && now.images.length === 0;
  if (settled || Date.now() > deadline) { done(now); } else { setTimeout(poll, 100); }
};
poll();
"""


@pytest.mark.parametrize("page", PAGES)
def test_page_loads_cleanly_with_images_and_equations(server, browser, page):
    browser.get(server + page)
    report = browser.execute_async_script(INSPECT)
    # The browser's own favicon request is not part of the page.
    console = [entry["message"] for entry in browser.get_log("browser")
               if entry["level"] == "SEVERE" and "favicon.ico" not in entry["message"]]
    assert console == [], console
    assert report["images"] == [], f"images that did not load: {report['images']}"
    assert report["unrendered"] == 0 and report["errors"] == 0, (
        f"{report['unrendered']} of {report['math']} equations unrendered, "
        f"{report['errors']} math errors")
    if page in SHOTS:
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        browser.save_screenshot(str(SCREENSHOTS / SHOTS[page]))


def test_every_thesis_figure_and_table_number_is_on_a_chapter_4_page(server, browser):
    text = ""
    for page in (p for p in PAGES if p.startswith("ch4/")):
        browser.get(server + page)
        text += browser.execute_async_script(INSPECT)["text"]
    wanted = [e.id for e in load_scorecard() if e.kind in ("figure", "table")
              and e.id.startswith(("Fig. 4.", "Table 4."))]
    missing = [item for item in wanted
               if not re.search(re.escape(item) + r"(?!\d)", text)]
    assert missing == []


def test_the_scorecard_table_has_one_row_per_item(server, browser):
    browser.get(server + "scorecard.html")
    browser.execute_async_script(INSPECT)             # the page (and MathJax) settled
    rows = browser.execute_script(
        "const t = [...document.querySelectorAll('table')].find(t => t.tHead && "
        "t.tHead.textContent.includes('status')); "
        "return t ? t.querySelectorAll('tbody > tr').length : -1;")
    assert rows == len(load_scorecard())


#: What a reader cannot see: the page wider than the window, a cell output or code block
#: whose text runs past its box, or a table wider than the article.
HIDDEN = """
const article = document.querySelector('.bd-article') || document.body;
const width = article.getBoundingClientRect().width;
const clipped = [...document.querySelectorAll('div.cell_output pre, div.output pre')]
  .filter(p => p.scrollWidth > p.clientWidth + 1).map(p => p.innerText.slice(0, 60));
const tables = [...article.querySelectorAll('table')]
  .filter(t => t.getBoundingClientRect().width > width + 1)
  .map(t => (t.tHead ? t.tHead.innerText : t.innerText).slice(0, 60));
return {page: document.documentElement.scrollWidth - window.innerWidth, clipped, tables};
"""


@pytest.mark.parametrize("width", [1280, 800])
def test_no_output_is_clipped_and_nothing_overflows(server, browser, width):
    """Issue 28: display traces, summaries and warnings were clipped; tables overflowed."""
    browser.set_window_size(width, 1000)
    failures = {}
    try:
        for page in PAGES:
            browser.get(server + page)
            browser.execute_async_script(INSPECT)
            found = browser.execute_script(HIDDEN)
            if found["page"] > 1 or found["clipped"] or found["tables"]:
                failures[page] = found
    finally:
        browser.set_window_size(1280, 1600)
    assert failures == {}
