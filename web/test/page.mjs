// Opening a report page (a run's or a calibration's) in headless Chromium (Debian's chromium,
// driven by playwright-core), as the page tests do: no network, software WebGL for the 3D view,
// every console error and page error collected.

import { resolve } from "node:path";
import { pathToFileURL } from "node:url";
import { chromium } from "playwright-core";
import { PNG } from "pngjs";

export function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
  });
}

/// folder/report.html in a new page of `browser`, once its script says it is ready; `errors`
/// collects the console's errors, the page's exceptions and any request off this machine.
export function openReport(browser, folder) {
  return openPage(browser, `${folder}/report.html`);
}

/// The page `file` (a run's report, a comparison, a calibration's report), as openReport.
export async function openPage(browser, file) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 2400 } });
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("request", (r) => { if (!r.url().startsWith("file:") && !r.url().startsWith("data:"))
                                errors.push(`network request to ${r.url()}`); });
  await page.goto(pathToFileURL(resolve(file)).href);
  await page.waitForFunction(() => window.grainlab && window.grainlab.ready, null,
                             { timeout: 60000 });
  return { page, errors };
}

/// Pixels of an element's screenshot within 24 of the colour rgb on every channel; of a chart
/// ("#chart-ID"), only those inside its plotting area (its legend's swatches have the same
/// colours).
export async function inkOf(page, selector, rgb) {
  const id = selector.startsWith("#chart-") ? selector.slice("#chart-".length) : null;
  const a = id ? await page.evaluate((i) => {
    const { left, top, right, bottom } = window.grainlab.charts[i].chartArea;
    return { left, top, right, bottom };
  }, id) : { left: 0, top: 0, right: Infinity, bottom: Infinity };
  const p = PNG.sync.read(await page.locator(selector).screenshot());
  let n = 0;
  for (let y = Math.ceil(a.top); y < Math.min(p.height, a.bottom); ++y)
    for (let x = Math.ceil(a.left); x < Math.min(p.width, a.right); ++x) {
      const i = 4 * (y * p.width + x);
      if (rgb.every((c, k) => Math.abs(p.data[i + k] - c) <= 24)) ++n;
    }
  return n;
}
