// Live.Keyboard: the agent asks on every decision (live.ask=always); the test presses
// a class key (1-7) while it asks. An experiment file after the two usual arguments
// takes the place of experiments/live.yaml (Live.KeyboardOnCliffWalking: another
// environment, drawn by its own view). Whenever the fused advice is accepted, the executed
// action is the advised class (unless the affordance model bypassed it), in the page's
// `decision` and in the session's log.jsonl. Prints key-press-to-decision latency,
// measured in the page (performance.now at keydown to the `decision` message).
import { LiveTest, actionName, check, readLog, summary, until } from "./helper.mjs";

const experiment = process.argv[4] || "experiments/live.yaml";
const test = new LiveTest(experiment === "experiments/live.yaml" ? "Keyboard" : "KeyboardOnCliffWalking");

await test.run(async (t) => {
  const irl = await t.startIrl({
    experiment,
    // A window long enough that a page slowed by a loaded machine still answers in it
    // (a key pressed after the window ends answers the next question); the agent never
    // waits that long when the keys come.
    overrides: ["live.ask=always", "live.advice_window=40", "live.pace=0", "run.episodes=3"],
  });
  const browser = await t.launchBrowser();
  const page = await t.openPage(browser, irl);
  const hello = await page.evaluate(() => window.irlLive.hello);
  check(Array.isArray(hello.actions) && hello.actions.length >= 2, `hello.actions: ${JSON.stringify(hello.actions)}`);
  check(hello.paused === false, `hello.paused is ${hello.paused}`);
  const keys = (hello.modalities || []).find((m) => m.source === "keys");
  check(keys, `no modality of source keys in hello.modalities: ${JSON.stringify(hello.modalities)}`);
  const buttons = await page.$$eval("#classes .class-btn", (els) => els.map((e) => e.dataset.label));
  check(JSON.stringify(buttons) === JSON.stringify(hello.actions), `class buttons ${buttons} are not hello.actions`);
  const lastKeys = await page.$$eval(".last-key", (els) => els.map((e) => e.textContent));
  check(lastKeys.length > 0 && lastKeys.every((k) => k === String(hello.actions.length)),
        `the key hints name ${lastKeys}, the environment has ${hello.actions.length} actions`);

  // The cleaning table's first moves from its start (hand free at home, goblet left):
  // a plausible person's advice; any class must do. In an environment of fewer
  // actions, the same keys wrapped round its actions.
  const plan = [1, 4, 3, 2, 6, 3, 7].map((k) => ((k - 1) % hello.actions.length) + 1);
  const rounds = [];
  for (let i = 0; i < plan.length; i += 1) {
    // Asked on every decision with a long window: each question waits for its key.
    // The agent's open question: the last ask that no decision answered yet.
    const ask = await t.waitIn(page, () => {
      const msgs = window.irlLive.messages;
      const asks = msgs.filter((m) => m && m.type === "ask");
      const a = asks[asks.length - 1];
      return a && !msgs.some((m) => m && m.type === "decision" && m.episode === a.episode && m.step === a.step) && a;
    }, 15000, `ask #${i + 1}`);
    check(ask.window > 0, `ask without a window: ${JSON.stringify(ask)}`);
    await t.waitIn(page, () => document.querySelector("#ask").dataset.asking === "true", 45000, "the ask prompt");
    const label = hello.actions[plan[i] - 1];
    await page.keyboard.press(String(plan[i]));
    const round = await t.waitIn(page, (episode, step) => {
      const msgs = window.irlLive.messages;
      let a = -1;
      for (let k = msgs.length - 1; k >= 0; k -= 1) {
        if (msgs[k] && msgs[k].type === "ask" && msgs[k].episode === episode && msgs[k].step === step) { a = k; break; }
      }
      const d = msgs.findIndex((m, k) => k > a && m && m.type === "decision" && m.episode === episode && m.step === step);
      if (a < 0 || d < 0) return null;
      const between = msgs.slice(a + 1, d);
      return {
        decision: msgs[d],
        fused: between.filter((m) => m && m.type === "fused").pop() ?? null,
        predictions: between.filter((m) => m && m.type === "prediction"),
      };
    }, 15000, `the decision of episode ${ask.episode} step ${ask.step}`, ask.episode, ask.step);
    round.label = label;
    round.ask = ask;
    rounds.push(round);
    const d = round.decision;
    t.log(`asked at episode ${ask.episode} step ${ask.step}; key ${plan[i]} (${label}); fused ` +
          `${round.fused ? `${round.fused.label} ${round.fused.confidence} accepted=${round.fused.accepted}` : "none"}; ` +
          `executed ${actionName(hello, d.action)} advised=${d.advised} bypasses=${d.bypasses}`);
  }
  // Pause (the button says Pause while running) so that nothing waits on us.
  await page.click("#play");
  await t.waitIn(page, () => window.irlLive.messages.some((m) => m && m.type === "pace" && m.paused === true),
                 5000, "the pace message saying paused");

  let accepted = 0;
  for (const r of rounds) {
    const d = r.decision;
    check(d.asked === true, `decision of a step the agent asked about says asked=${d.asked}`);
    const isKey = (p) => p.modality === keys.name && p.label === r.label && Number(p.confidence) === 1;
    if (!r.predictions.some(isKey)) t.log(`note: the ${keys.name} prediction of step ${d.step} came after its decision`);
    check(r.fused, `no fused message between the ask and the decision of step ${d.step}`);
    if (r.fused.accepted) {
      accepted += 1;
      check(r.fused.label === r.label, `fused label ${r.fused.label}, the key said ${r.label}`);
      const action = actionName(hello, d.action);
      check(action === r.label || Number(d.bypasses) > 0,
            `accepted advice ${r.label} but the agent executed ${action} (bypasses ${d.bypasses})`);
      if (Number(d.bypasses) === 0) check(d.advised === true, `accepted, executed advice with advised=${d.advised}`);
    }
  }
  check(accepted > 0, "no advice by key was accepted");
  // One keys prediction per key pressed, in order, each of confidence 1.
  const keyPredictions = (await t.messages(page, "prediction")).filter((p) => p.modality === keys.name);
  check(JSON.stringify(keyPredictions.map((p) => p.label)) === JSON.stringify(rounds.map((r) => r.label)) &&
        keyPredictions.every((p) => Number(p.confidence) === 1),
        `the ${keys.name} predictions ${JSON.stringify(keyPredictions)} are not the keys pressed`);

  // The session's log says the same, one step line per executed decision (written
  // once the next action is known, SARSA's: so the last round's line may still wait).
  const logged = rounds.slice(0, -1);
  const lines = await until(() => {
    const log = readLog(irl.session).filter((l) => l.type === "step");
    return logged.every((r) => log.some((l) => l.episode === r.decision.episode && l.step === r.decision.step)) && log;
  }, 5000, "log.jsonl's step lines for every round");
  for (const r of rounds) {
    const line = lines.find((l) => l.episode === r.decision.episode && l.step === r.decision.step);
    if (!line) continue;
    const action = actionName(hello, line.action);
    check(action === actionName(hello, r.decision.action),
          `log.jsonl step ${line.episode}/${line.step} action ${action}, the page's decision ${r.decision.action}`);
    // The log's `accepted`: the executed action was the accepted advice.
    if (!r.fused.accepted) check(!line.accepted, `log.jsonl accepted=${line.accepted}, the fused advice was not`);
    if (r.fused.accepted && Number(line.bypasses ?? 0) === 0) {
      check(action === r.label && (line.advised ?? line.accepted) === true,
            `log.jsonl: accepted ${r.label}, executed ${action}, accepted/advised=${line.advised ?? line.accepted}`);
    }
  }

  // What the page shows for the last decision.
  const last = rounds[rounds.length - 1].decision;
  const shown = await page.$eval("#action", (e) => e.textContent);
  check(shown === actionName(hello, last.action) || shown === String(last.action),
        `the page shows action ${shown}, the last decision was ${last.action}`);

  // The environment's view reached the page as a decoded frame of the host's size.
  const image = await t.waitIn(page, () => {
    const img = document.querySelector("#frame");
    return img.complete && img.naturalWidth > 0 && { w: img.naturalWidth, h: img.naturalHeight };
  }, 5000, "a decoded view of the environment in the page");
  check(image.w === 800 && image.h === 560, `the view is ${image.w} x ${image.h}, not 800 x 560`);

  const latencies = await page.evaluate(() => window.irlLive.latencies.filter((l) => l.kind === "key"));
  check(latencies.length >= rounds.length, `${latencies.length} key latencies for ${rounds.length} rounds`);
  console.log(`Live.Keyboard: key press to decision: ${summary(latencies.map((l) => l.ms))}`);
  await t.screenshot(page, experiment === "experiments/live.yaml" ? "live-keyboard" : "live-cliff");
});
