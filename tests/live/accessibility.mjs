// Live.Accessibility: the page passes an accessibility audit, and the keyboard reaches
// every control. The audit is axe-core (npm, pinned in web/package-lock.json), the
// engine of Lighthouse's accessibility category, with the WCAG 2.0 and 2.1 A and AA
// rules, run on the page of experiments/live_gestures.yaml (keys, voice and the gesture
// card) as it first shows and while the agent asks: every violation fails the test,
// named with its elements. The layout holds still: every card, heading, control and
// counter keeps its place and size while the agent asks, after the answer and when it
// asks again, and no text is cut off by its box. Then Tab, from the top of the page,
// focuses every visible control (buttons, selects, the pace slider) before it comes
// round again.
import fs from "node:fs";
import path from "node:path";
import { LiveTest, bounded, check, cutOff, runCommand } from "./helper.mjs";

const test = new LiveTest("Accessibility");
const bankTool = process.argv[4];

async function audit(t, page, when) {
  const axe = path.join(t.source, "web", "node_modules", "axe-core", "axe.min.js");
  check(fs.existsSync(axe), `axe-core is not in web/node_modules (tools/install-deps.sh runs npm ci there): ${axe}`);
  // Evaluated through the DevTools protocol: the page's CSP allows no injected script tag.
  if (!(await page.evaluate(() => typeof window.axe === "object"))) await page.evaluate(fs.readFileSync(axe, "utf8"));
  const result = await bounded(page.evaluate(async () => {
    const r = await window.axe.run(document, {
      runOnly: { type: "tag", values: ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"] },
      resultTypes: ["violations"],
    });
    return {
      violations: r.violations.map((v) => ({
        id: v.id, impact: v.impact, help: v.help,
        nodes: v.nodes.slice(0, 5).map((n) => `${n.target.join(" ")}: ${n.failureSummary?.split("\n").slice(1).join(" ").trim()}`),
      })),
      passes: r.passes.length,
    };
  }), 30000, `the audit ${when}`);
  t.log(`audit ${when}: ${result.violations.length} violations`);
  check(result.violations.length === 0,
        `the page ${when} fails the audit:\n${result.violations.map((v) =>
          `  ${v.id} (${v.impact}): ${v.help}\n    ${v.nodes.join("\n    ")}`).join("\n")}`);
}

/// Where the page's boxes are: every visible card, heading, control and counter. In the
/// page, so that a MutationObserver can take them the moment a state begins.
function pageBoxes() {
  const out = {};
  const all = document.querySelectorAll(".card, h2, button, select, input, .counters div, #frame");
  all.forEach((e, i) => {
    if (e.offsetParent === null) return;
    const r = e.getBoundingClientRect();
    out[`${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ""} ${e.dataset.label || e.className || ""} (${i})`] =
      [r.x, r.y, r.width, r.height].map(Math.round).join(",");
  });
  return out;
}

function boxes(page) {
  return page.evaluate(pageBoxes);
}

function moved(before, after) {
  const keys = new Set([...Object.keys(before), ...Object.keys(after)]);
  return [...keys].filter((k) => before[k] !== after[k]).map((k) => `${k}: ${before[k]} -> ${after[k]}`);
}

/// Every visible, enabled control, and those Tab reaches from the top of the page.
async function tabOrder(page) {
  const controls = await page.evaluate(() => {
    const visible = (e) => e.offsetParent !== null && getComputedStyle(e).visibility !== "hidden";
    const all = [...document.querySelectorAll("button, select, input, textarea, a[href], [tabindex]")]
      .filter((e) => visible(e) && !e.disabled && e.tabIndex >= 0);
    all.forEach((e, i) => { e.dataset.a11yId = String(i); });
    return all.map((e) => `${e.tagName.toLowerCase()}#${e.id || e.dataset.label || e.dataset.mode || e.dataset.model || e.textContent.trim().slice(0, 20)}`);
  });
  await page.evaluate(() => { document.activeElement?.blur(); window.scrollTo(0, 0); });
  const reached = new Set();
  for (let i = 0; i < controls.length + 5; i += 1) {
    await page.keyboard.press("Tab");
    const id = await page.evaluate(() => document.activeElement?.dataset?.a11yId ?? null);
    if (id !== null) reached.add(Number(id));
  }
  return controls.filter((_, i) => !reached.has(i));
}

await test.run(async (t) => {
  check(bankTool && fs.existsSync(bankTool), `usage: node accessibility.mjs IRL SOURCE_DIR GESTURE_BANK_TOOL (got ${bankTool})`);
  const bank = path.join(t.tmp, "bank");  // a small one: the gesture recogniser's training
  const made = await runCommand(bankTool, ["--out", bank, "--subjects", "2", "--train-subjects", "1",
    "--takes", "1", "--threads", "1"], { timeoutMs: 60000 });
  check(made.code === 0, `the gesture bank tool failed: ${made.stderr}`);
  const irl = await t.startIrl({
    experiment: "experiments/live_gestures.yaml",
    overrides: [`feedback.modalities.gestures.bank=${path.join(bank, "manifest.csv")}`,
      "live.ask=always", "live.advice_window=60", "run.episodes=1000"],
  });
  const browser = await t.launchBrowser();
  const page = await t.openPage(browser, irl);
  await audit(t, page, "as it first shows");

  // The agent asks on every decision and waits a minute for the answer.
  await t.waitIn(page, () => document.querySelector("#ask").dataset.asking === "true", 20000, "the ask prompt");
  await audit(t, page, "while the agent asks");

  // The layout while it asks, once the answer is in, and when it asks again.
  const asking = await boxes(page);
  const cut = await cutOff(page);
  check(cut.length === 0, `text cut off: ${cut.join("; ")}`);
  // The boxes are taken the moment the prompt turns off and on again.
  await page.evaluate(`window.pageBoxes = ${pageBoxes.toString()};`);
  await page.evaluate(() => {
    const el = document.querySelector("#ask");
    window.layoutSeen = [];
    new MutationObserver(() => window.layoutSeen.push({ asking: el.dataset.asking, boxes: window.pageBoxes() }))
      .observe(el, { attributes: true, attributeFilter: ["data-asking"] });
  });
  await page.keyboard.press("1");
  const seen = await t.waitIn(page, () => {
    const s = window.layoutSeen;
    const off = s.findIndex((x) => x.asking === "false");
    const on = s.findIndex((x, i) => i > off && x.asking === "true");
    return off >= 0 && on > off && [s[off].boxes, s[on].boxes];
  }, 20000, "the answered ask and the next one");
  const [answered, again] = seen;
  const moves = [...moved(asking, answered), ...moved(asking, again)];
  check(moves.length === 0, `the layout moved:\n  ${moves.join("\n  ")}`);
  check((await cutOff(page)).length === 0, `text cut off after the answer: ${(await cutOff(page)).join("; ")}`);
  t.log(`the layout held still (${Object.keys(asking).length} boxes) and nothing is cut off`);

  const missed = await tabOrder(page);
  check(missed.length === 0, `Tab never reaches: ${missed.join(", ")}`);
  t.log("Tab reaches every control");
  await t.screenshot(page, "live-accessibility");
});
