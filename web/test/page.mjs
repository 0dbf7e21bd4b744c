// Opening a report page (a run's or a calibration's) in headless Chromium (Debian's chromium,
// driven by playwright-core), as the page tests do: no network, software WebGL for the 3D view,
// every console error and page error collected.

import { resolve } from "node:path";
import { pathToFileURL } from "node:url";
import { chromium } from "playwright-core";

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
export async function openReport(browser, folder) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 2400 } });
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("request", (r) => { if (!r.url().startsWith("file:") && !r.url().startsWith("data:"))
                                errors.push(`network request to ${r.url()}`); });
  await page.goto(pathToFileURL(resolve(folder, "report.html")).href);
  await page.waitForFunction(() => window.grainlab && window.grainlab.ready, null,
                             { timeout: 60000 });
  return { page, errors };
}
