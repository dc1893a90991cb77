// Live.TwoPages: two pages at once receive the same steps: the same episode, step
// and action sequence, and each sees the pace controls the other uses.
import { LiveTest, check, until } from "./helper.mjs";

const test = new LiveTest("TwoPages");

const steps = () => window.irlLive.messages
  .filter((m) => m && (m.type === "step" || m.type === "decision" || m.type === "episode" ||
                       (m.type === "pace" && m.paused === true)))
  .map((m) => m.type === "pace" ? "paused" : `${m.type} ${m.episode}/${m.step ?? m.steps} ${m.action ?? m.return}`);

await test.run(async (t) => {
  const irl = await t.startIrl({
    overrides: ["live.paused=true", "live.pace=25", "run.episodes=1000", "feedback.probability=0"],
  });
  const browser = await t.launchBrowser();
  const a = await t.openPage(browser, irl, { label: "page A" });
  const b = await t.openPage(browser, irl, { label: "page B" });

  await a.bringToFront();
  await a.click("#play");
  await t.waitIn(b, () => window.irlLive.messages.some((m) => m && m.type === "pace" && m.paused === false),
                 5000, "page B to see page A's play");
  await t.waitIn(b, () => (window.irlLive.counts.step || 0) >= 40, 20000, "40 steps on page B");
  await b.bringToFront();
  await b.click("#play");  // Pause, from the other page
  for (const [name, page] of [["A", a], ["B", b]]) {
    await t.waitIn(page, () => window.irlLive.messages.some((m) => m && m.type === "pace" && m.paused === true),
                   5000, `page ${name} to see page B's pause`);
  }

  const seqA = await a.evaluate(steps);
  const seqB = await b.evaluate(steps);
  const cut = (s) => s.slice(0, s.indexOf("paused"));
  // The agent starts with the first page; the second may connect after its first
  // decision: compare from the first message both pages saw.
  const [fullA, sb] = [cut(seqA), cut(seqB)];
  const sa = fullA.slice(Math.max(0, fullA.indexOf(sb[0])));
  t.log(`page A: ${sa.length} messages up to the pause, page B: ${sb.length}`);
  check(sa.filter((s) => s.startsWith("step")).length >= 40, `page A saw ${sa.length} step messages`);
  const firstDiff = sa.findIndex((s, i) => s !== sb[i]);
  check(sa.length === sb.length && firstDiff < 0,
        `the pages differ at ${firstDiff}: A ${sa[firstDiff]} / B ${sb[firstDiff]} (lengths ${sa.length}, ${sb.length})`);
  const frames = await Promise.all([a, b].map((p) => p.evaluate(() => window.irlLive.framesReceived)));
  check(frames[0] > 0 && frames[1] > 0, `frames received: A ${frames[0]}, B ${frames[1]}`);
  // The page writes its counters on the next frame or within 120 ms; a page in the
  // background runs its timers about once a second, so its display may lag the
  // messages it has: both must show the same step within a few seconds.
  let shown = [];
  try {
    await until(async () => {
      shown = await Promise.all([a, b].map((p) => p.$eval("#step", (e) => e.textContent)));
      return shown[0] === shown[1];
    }, 5000, "both pages to show the same step");
  } catch {
    check(false, `the pages show step ${shown[0]} and ${shown[1]} after 5 s`);
  }
  console.log(`Live.TwoPages: ${sa.filter((s) => s.startsWith("step")).length} steps, identical on both pages; frames A ${frames[0]}, B ${frames[1]}`);
  await a.bringToFront();
  await t.screenshot(a, "live-twopages-a");
  await b.bringToFront();
  await t.screenshot(b, "live-twopages-b");

  // irl live stopped (as by Ctrl-C): each tab says the session ended, and stops
  // reconnecting.
  irl.child.kill("SIGINT");
  for (const [name, page] of [["A", a], ["B", b]]) {
    await t.waitIn(page, () => document.querySelector("#connection-text").textContent === "session ended: irl live stopped",
                   10000, `page ${name} to say the session ended`);
  }
});
