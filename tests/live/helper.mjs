// Shared parts of the Live.* browser tests: start the real `irl live`, drive
// Debian's Chromium through puppeteer-core (from web/node_modules), bounded waits,
// the session folder's files, screenshots, and a cleanup that always runs.
//
//   node tests/live/NAME.mjs IRL SOURCE_DIR
//
// Every test kills what it started (irl live, chromium) on success, on failure and
// on its own watchdog, which fires well before ctest's TIMEOUT.
import { spawn, execFile } from "node:child_process";
import crypto from "node:crypto";
import fs from "node:fs";
import { createRequire } from "node:module";
import os from "node:os";
import path from "node:path";
import readline from "node:readline";

export const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

export function sha256(bytes) {
  return crypto.createHash("sha256").update(bytes).digest("hex");
}

export class TestFailure extends Error {}

export function check(condition, message) {
  if (!condition) throw new TestFailure(message);
}

/// Resolves `promise` or fails after `ms` with `what` in the message.
export async function bounded(promise, ms, what) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new TestFailure(`timed out after ${ms} ms: ${what}`)), ms);
  });
  try {
    return await Promise.race([promise, timeout]);
  } finally {
    clearTimeout(timer);
  }
}

/// Polls `fn` (sync or async) until it returns a truthy value; fails after `ms`.
export async function until(fn, ms, what, every = 50) {
  const end = Date.now() + ms;
  for (;;) {
    const value = await fn();
    if (value) return value;
    if (Date.now() > end) throw new TestFailure(`timed out after ${ms} ms: ${what}`);
    await sleep(every);
  }
}

/// Runs a command to its end (bounded); resolves {code, stdout, stderr}.
export function runCommand(command, args, { cwd, timeoutMs = 30000 } = {}) {
  return new Promise((resolve) => {
    execFile(command, args, { cwd, timeout: timeoutMs, maxBuffer: 16 << 20 }, (error, stdout, stderr) => {
      const code = error ? (typeof error.code === "number" ? error.code : -1) : 0;
      resolve({ code, stdout: String(stdout), stderr: String(stderr), error });
    });
  });
}

/// The session's log.jsonl, parsed; a partial last line (still being written) is dropped.
export function readLog(sessionDir) {
  const file = path.join(sessionDir, "log.jsonl");
  if (!fs.existsSync(file)) return [];
  const lines = fs.readFileSync(file, "utf8").split("\n");
  const out = [];
  for (const line of lines) {
    if (!line.trim()) continue;
    try {
      out.push(JSON.parse(line));
    } catch {
      // the partial last line
    }
  }
  return out;
}

/// A class name for an action given as a name or an index into hello.actions.
export function actionName(hello, action) {
  if (typeof action === "number" && hello && Array.isArray(hello.actions)) return hello.actions[action];
  return action;
}

/// One test: its arguments, temp dir, the processes it starts and their cleanup.
export class LiveTest {
  constructor(name, { watchdogMs = 55000 } = {}) {
    this.name = name;
    const [irl, source] = process.argv.slice(2);
    if (!irl || !source) {
      console.error(`usage: node ${name}.mjs IRL SOURCE_DIR`);
      process.exit(2);
    }
    this.irl = path.resolve(irl);
    this.source = path.resolve(source);
    this.tmp = fs.mkdtempSync(path.join(os.tmpdir(), `irl-live-${name.toLowerCase()}-`));
    this.children = [];
    this.browsers = [];
    this.pageErrors = [];
    this.watchdogMs = watchdogMs;
    this.started = Date.now();
  }

  log(...args) {
    const t = ((Date.now() - this.started) / 1000).toFixed(1).padStart(5);
    console.log(`[${this.name} ${t}s]`, ...args);
  }

  puppeteer() {
    const require = createRequire(path.join(this.source, "web", "package.json"));
    try {
      return require("puppeteer-core");
    } catch (error) {
      throw new TestFailure(
        `puppeteer-core is not in ${this.source}/web/node_modules (tools/install-deps.sh runs npm ci there): ${error.message}`);
    }
  }

  /// Starts `irl live` on the experiment with --port 0 --results TMP; resolves when
  /// it has printed its URL and session folder.
  async startIrl({ experiment = "experiments/live.yaml", overrides = [], args = [] } = {}) {
    const argv = ["live", path.join(this.source, experiment), ...overrides,
                  "--port", "0", "--results", path.join(this.tmp, "results"),
                  "--ui", path.join(this.source, "web"), ...args];
    this.log("starting", this.irl, argv.join(" "));
    // In the build tree, so that the affordance network trained once (cache/) serves
    // every later run instead of being trained again per test.
    let cwd = path.dirname(path.dirname(this.irl));
    try {
      fs.accessSync(cwd, fs.constants.W_OK);
    } catch {
      cwd = this.tmp;
    }
    const child = spawn(this.irl, argv, { cwd, stdio: ["ignore", "pipe", "pipe"] });
    const proc = { child, stdout: [], stderr: "", exited: null };
    this.children.push(proc);
    child.stderr.setEncoding("utf8");
    child.stderr.on("data", (d) => { proc.stderr += d; });
    child.on("exit", (code, signal) => { proc.exited = { code, signal }; });
    const lines = readline.createInterface({ input: child.stdout });
    const waiting = [];
    lines.on("line", (line) => {
      proc.stdout.push(line);
      for (const w of waiting.splice(0)) w();
    });
    const nextLine = async (i) => {
      while (proc.stdout.length <= i) {
        if (proc.exited) {
          throw new TestFailure(`irl live exited (${JSON.stringify(proc.exited)}) before printing line ${i + 1}; stderr:\n${proc.stderr}`);
        }
        await new Promise((resolve) => { waiting.push(resolve); setTimeout(resolve, 100); });
      }
      return proc.stdout[i];
    };
    const first = await bounded(nextLine(0), 30000, "irl live's first stdout line (its URL)");
    const open = /^irl live: open (https?:\/\/\S+)\s*$/.exec(first);
    check(open, `irl live's first line is not "irl live: open URL": ${first}`);
    const second = await bounded(nextLine(1), 10000, "irl live's second stdout line (its session)");
    const sess = /^irl live: session (.+?)\s*$/.exec(second);
    check(sess, `irl live's second line is not "irl live: session DIR": ${second}`);
    const url = new URL(open[1]);
    proc.url = url.href;
    proc.origin = url.origin;
    proc.port = Number(url.port);
    proc.token = url.pathname.split("/")[1];  // the page lives at /TOKEN/
    proc.session = path.resolve(this.tmp, sess[1]);
    this.log("irl live at", proc.url, "session", proc.session);
    return proc;
  }

  async launchBrowser({ audioFile, protocolTimeout = 30000, extraArgs = [] } = {}) {
    const puppeteer = this.puppeteer();
    const userDataDir = fs.mkdtempSync(path.join(this.tmp, "chromium-"));
    const args = [
      "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync",
      "--no-default-browser-check", "--disable-features=Translate,MediaRouter,OptimizationHints",
      "--autoplay-policy=no-user-gesture-required",
      "--disable-background-timer-throttling", "--disable-renderer-backgrounding",
      "--disable-backgrounding-occluded-windows",
      `--user-data-dir=${userDataDir}`,
      "--use-fake-ui-for-media-stream", "--use-fake-device-for-media-stream",
    ];
    if (audioFile) args.push(`--use-file-for-fake-audio-capture=${audioFile}`);
    args.push(...extraArgs);
    const browser = await bounded(puppeteer.launch({
      executablePath: process.env.IRL_CHROMIUM || "/usr/bin/chromium",
      headless: true,
      args,
      protocolTimeout,
    }), 30000, "chromium to start");
    this.browsers.push(browser);
    return browser;
  }

  /// A page of the live UI at 1280 x 800, its console and errors reported; resolves
  /// once the page has its `hello`.
  async openPage(browser, proc, { label = "page", before = null } = {}) {
    const page = await browser.newPage();
    if (before) await before(page);  // e.g. request interception, before the first request
    await page.setViewport({ width: 1280, height: 800 });
    page.on("pageerror", (error) => {
      this.pageErrors.push(String(error.message || error));
      this.log(`${label} error:`, error.message || error);
    });
    page.on("console", (m) => {
      if (m.type() === "error" || m.type() === "warning") this.log(`${label} console.${m.type()}:`, m.text());
    });
    const response = await bounded(page.goto(proc.url, { waitUntil: "load" }), 20000, `${label} to load`);
    check(response && response.status() === 200, `${label}: GET ${proc.url} answered ${response && response.status()}`);
    await this.waitIn(page, () => window.irlLive && window.irlLive.hello && window.irlLive.connected,
                      15000, `${label} to connect and receive hello`);
    return page;
  }

  /// page.waitForFunction, bounded, with a readable failure.
  async waitIn(page, fn, ms, what, ...args) {
    try {
      const handle = await page.waitForFunction(fn, { timeout: ms, polling: 20 }, ...args);
      return await handle.jsonValue();
    } catch (error) {
      throw new TestFailure(`timed out after ${ms} ms waiting for ${what} (${error.message.split("\n")[0]})`);
    }
  }

  /// Presses one button of a segmented control (aria-pressed) with the mouse, and checks
  /// that the press took: on a loaded machine a frame can hold the page for a second, and
  /// a card above that changed height meanwhile moves the button from under the pointer.
  /// Pressing a segment twice is harmless, so a missed press is retried (3 at most).
  async choose(page, selector) {
    for (let attempt = 1; ; ++attempt) {
      await page.click(selector);
      try {
        await page.waitForFunction((s) => document.querySelector(s).getAttribute("aria-pressed") === "true",
                                   { timeout: 15000, polling: 20 }, selector);
        return;
      } catch (error) {
        const pressed = await page.$eval(selector, (e) => Array.from(e.parentElement.children,
          (b) => `${b.textContent.trim()}=${b.getAttribute("aria-pressed")}`));
        if (attempt === 3) throw new TestFailure(`pressing ${selector} did not take in 3 clicks (${pressed.join(", ")})`);
        this.log(`the click on ${selector} did not take in 15 s (${pressed.join(", ")}); clicking again`);
      }
    }
  }

  /// The page's text messages of `type` (all when none given).
  messages(page, type) {
    return page.evaluate((t) => window.irlLive.messages.filter((m) => m && (!t || m.type === t)), type ?? null);
  }

  screenshotDir() {
    const dir = process.env.IRL_LIVE_SCREENSHOTS || this.tmp;
    fs.mkdirSync(dir, { recursive: true });
    return dir;
  }

  async screenshot(page, name) {
    const file = path.join(this.screenshotDir(), `${name}.png`);
    await bounded(page.screenshot({ path: file }), 15000, `screenshot ${name}`);
    this.log("screenshot", file);
    return file;
  }

  async cleanup() {
    for (const browser of this.browsers.splice(0)) {
      try {
        await bounded(browser.close(), 5000, "chromium to close");
      } catch {
        try { browser.process()?.kill("SIGKILL"); } catch { /* gone */ }
      }
    }
    for (const proc of this.children.splice(0)) {
      if (proc.exited) continue;
      proc.child.kill("SIGTERM");
      const end = Date.now() + 3000;
      while (!proc.exited && Date.now() < end) await sleep(50);
      if (!proc.exited) proc.child.kill("SIGKILL");
    }
  }

  killAllNow() {
    for (const browser of this.browsers) {
      try { browser.process()?.kill("SIGKILL"); } catch { /* gone */ }
    }
    for (const proc of this.children) {
      try { if (!proc.exited) proc.child.kill("SIGKILL"); } catch { /* gone */ }
    }
  }

  /// Runs the test body; exits 0 on success, 1 on failure (after cleanup, always).
  async run(body) {
    const watchdog = setTimeout(() => {
      console.error(`[${this.name}] FAILED: the whole test took over ${this.watchdogMs / 1000} s`);
      this.dumpStderr();
      this.killAllNow();
      process.exit(1);
    }, this.watchdogMs);
    const onSignal = (signal) => {
      console.error(`[${this.name}] ${signal}: cleaning up`);
      this.killAllNow();
      process.exit(1);
    };
    process.on("SIGTERM", onSignal);
    process.on("SIGINT", onSignal);
    let failed = false;
    try {
      await body(this);
      check(this.pageErrors.length === 0, `the page threw: ${this.pageErrors.join("; ")}`);
    } catch (error) {
      failed = true;
      console.error(`[${this.name}] FAILED: ${error instanceof TestFailure ? error.message : error.stack || error}`);
      this.dumpStderr();
    } finally {
      await this.cleanup();
      clearTimeout(watchdog);
    }
    if (!failed) this.log(`passed in ${((Date.now() - this.started) / 1000).toFixed(1)} s`);
    // Kept when asked: always with IRL_LIVE_KEEP, after a failure with IRL_KEEP_TEST_DIRS
    // (as the C++ tests keep theirs).
    if (process.env.IRL_LIVE_KEEP || (failed && process.env.IRL_KEEP_TEST_DIRS)) {
      console.error(`[${this.name}] kept ${this.tmp}`);
    } else {
      this.removeTemp();
    }
    process.exit(failed ? 1 : 0);
  }

  /// The temp dir goes, screenshots and all (IRL_LIVE_SCREENSHOTS=DIR keeps them in DIR).
  removeTemp() {
    fs.rmSync(this.tmp, { recursive: true, force: true, maxRetries: 3 });
  }

  dumpStderr() {
    for (const proc of this.children) {
      if (proc.stderr.trim()) console.error(`--- irl live stderr ---\n${proc.stderr.trimEnd().split("\n").slice(-40).join("\n")}`);
    }
  }
}

/// Statistics of a list of milliseconds, for printing.
export function summary(ms) {
  if (!ms.length) return "none";
  const sorted = [...ms].sort((a, b) => a - b);
  const median = sorted[Math.floor(sorted.length / 2)];
  return `n=${ms.length} median ${median.toFixed(1)} ms, min ${sorted[0].toFixed(1)} ms, max ${sorted[sorted.length - 1].toFixed(1)} ms`;
}

/// Leaf text that its box cuts off (clipped or ellipsised), or that overflows its card.
export function cutOff(page) {
  return page.evaluate(() => {
    const cut = [];
    for (const e of document.querySelectorAll("body *")) {
      if (e.offsetParent === null || e.children.length > 0 || !e.textContent.trim()) continue;
      const style = getComputedStyle(e);
      const clips = style.overflowX !== "visible" || style.textOverflow === "ellipsis";
      const card = e.closest(".card");
      const r = e.getBoundingClientRect(), c = card?.getBoundingClientRect();
      if ((clips && e.scrollWidth > e.clientWidth + 1) || (c && (r.right > c.right + 1 || r.left < c.left - 1)))
        cut.push(`${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ""} "${e.textContent.trim().slice(0, 40)}"`);
    }
    return cut;
  });
}
