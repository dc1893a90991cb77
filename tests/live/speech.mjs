// Live.Speech: an utterance made at test time (espeak-ng, 16 kHz mono with
// half a second of silence around it) is Chromium's fake microphone; the test holds
// push-to-talk (space) for the utterance's length while the agent asks. A speech
// prediction arrives, then the fused advice, and when it is accepted the executed
// action is its label. The session's utterances/0001.wav is byte for byte the WAV the
// page sent; a correction reaches manifest.csv; the session's manifest.csv loads as a
// bank (`irl recognizer eval --split all` exits 0). Prints end-of-utterance-to-decision
// latency.
import fs from "node:fs";
import path from "node:path";
import { actionName, check, cutOff, LiveTest, readLog, runCommand, sha256, sleep, until } from "./helper.mjs";

const test = new LiveTest("Speech");
// "go left" in espeak-ng's en-us voice is heard as "oh you" by pocketsphinx (speech_docks);
// "move to the left", another go_left sentence of configs/speech/sentences.yaml, is heard.
const SAID = "move to the left";
const MEANT = "go_left";

function parseCsv(text) {
  const rows = text.split(/\r?\n/).filter((l) => l.length).map((l) => l.split(","));
  const header = rows.shift() || [];
  return rows.map((r) => Object.fromEntries(header.map((h, i) => [h, r[i]])));
}

await test.run(async (t) => {
  // The utterance, made now.
  const raw = path.join(t.tmp, "said.wav");
  const wav = path.join(t.tmp, "utterance.wav");
  let r = await runCommand("espeak-ng", ["-v", "en-us", "-w", raw, SAID]);
  check(r.code === 0, `espeak-ng failed: ${r.stderr}`);
  r = await runCommand("sox", ["-R", raw, "-r", "16000", "-c", "1", "-b", "16", wav, "pad", "0.5", "0.5"]);
  check(r.code === 0, `sox failed: ${r.stderr}`);
  r = await runCommand("soxi", ["-D", wav]);
  const seconds = Number(r.stdout.trim());
  check(seconds > 1 && seconds < 5, `the utterance lasts ${r.stdout.trim()} s`);
  t.log(`utterance "${SAID}": ${seconds.toFixed(2)} s`);

  const irl = await t.startIrl({
    overrides: ["live.ask=always", "live.advice_window=10", "live.pace=0", "run.episodes=3", "live.paused=true"],
  });
  const browser = await t.launchBrowser({ audioFile: wav });
  const page = await t.openPage(browser, irl);
  const hello = await page.evaluate(() => window.irlLive.hello);
  const speech = (hello.modalities || []).find((m) => m.source === "microphone");
  check(speech, `no modality of source microphone in hello.modalities: ${JSON.stringify(hello.modalities)}`);

  // The microphone, in push-to-talk mode.
  await t.choose(page, '.seg[data-mode="ptt"]');
  await t.waitIn(page, () => window.irlLive.mic.ready || window.irlLive.mic.error, 10000, "the microphone to start");
  const micError = await page.evaluate(() => window.irlLive.mic.error);
  check(!micError, `the microphone did not start: ${micError}`);

  // The agent asks at once (paused, its question waits for the person).
  const ask = await t.waitIn(page, () => window.irlLive.messages.find((m) => m && m.type === "ask"), 15000, "ask");
  t.log(`asked at episode ${ask.episode} step ${ask.step} (window ${ask.window} s)`);

  // The fake microphone plays the file in a loop: wait for the speech to pass, then for
  // 0.4 s of its trailing silence (0.5 s long at least), so that holding for the file's length
  // takes one whole utterance with silence around it.
  try {
    await page.evaluate(async (maxMs) => {
      const end = performance.now() + maxMs;
      const pause = () => new Promise((resolve) => setTimeout(resolve, 5));
      while (window.irlLive.mic.level < -40) {
        if (performance.now() > end) throw new Error(`no speech heard (level ${window.irlLive.mic.level} dB)`);
        await pause();
      }
      let quietSince = null;
      for (;;) {
        const now = performance.now();
        if (now > end) throw new Error("the speech did not end");
        if (window.irlLive.mic.level < -60) {
          quietSince ??= now;
          if (now - quietSince >= 400) return;
        } else {
          quietSince = null;
        }
        await pause();
      }
    }, 3 * seconds * 1000 + 2000);
  } catch (error) {
    check(false, `the fake microphone: ${error.message}`);
  }
  await page.keyboard.down("Space");
  await t.waitIn(page, () => window.irlLive.mic.recording, 10000, "recording to start on space");
  await sleep(seconds * 1000);
  await page.keyboard.up("Space");

  const sent = await t.waitIn(page, () => window.irlLive.sentUtterances.length > 0 && window.irlLive.sentUtterances[0].sha256
    && window.irlLive.sentUtterances[0], 5000, "the page to send the WAV");
  t.log(`sent ${sent.bytes} bytes (${sent.seconds.toFixed(2)} s), sha256 ${sent.sha256}`);
  check(Math.abs(sent.seconds - seconds) < 0.35, `sent ${sent.seconds} s for a hold of ${seconds} s`);

  // speech_begin went out on the press, before the WAV; then prediction, fused, decision.
  const seq = await t.waitIn(page, (name, episode, step) => {
    const msgs = window.irlLive.messages;
    const p = msgs.findIndex((m) => m && m.type === "prediction" && m.modality === name);
    if (p < 0) return null;
    const f = msgs.findIndex((m, k) => k > p && m && m.type === "fused");
    if (f < 0) return null;
    const d = msgs.findIndex((m, k) => k > f && m && m.type === "decision" && m.episode === episode && m.step === step);
    if (d < 0) return null;
    return { prediction: msgs[p], fused: msgs[f], decision: msgs[d] };
  }, 15000, `a ${speech.name} prediction, then fused, then the decision`, speech.name, ask.episode, ask.step);
  const { prediction, fused, decision } = seq;
  t.log(`prediction ${JSON.stringify(prediction)}`);
  t.log(`fused ${JSON.stringify(fused)}`);
  t.log(`decision ${JSON.stringify(decision)}`);
  check(prediction.utterance !== undefined && prediction.utterance !== null, "the speech prediction names no utterance");
  const action = actionName(hello, decision.action);
  if (fused.accepted) {
    check(fused.label === prediction.label, `fused ${fused.label}, speech said ${prediction.label} (speech alone)`);
    check(action === fused.label || Number(decision.bypasses) > 0,
          `accepted ${fused.label}, executed ${action} (bypasses ${decision.bypasses})`);
  }
  if (prediction.label !== MEANT) t.log(`note: "${SAID}" was recognised as ${prediction.label}`);

  // The session keeps the exact bytes.
  const stored = path.join(irl.session, "utterances", "0001.wav");
  await until(() => fs.existsSync(stored) && fs.statSync(stored).size === sent.bytes, 5000,
              `${stored} of ${sent.bytes} bytes`);
  const storedHash = sha256(fs.readFileSync(stored));
  check(storedHash === sent.sha256, `utterances/0001.wav sha256 ${storedHash}, the page sent ${sent.sha256}`);

  // The log's step line for the decision, written once the next action is known: one
  // more decision, advised by key.
  if (!decision.terminal) {
    const asks = (await t.messages(page, "ask")).length;
    await page.click("#step-once");
    await t.waitIn(page, (n) => window.irlLive.messages.filter((m) => m && m.type === "ask").length > n, 15000, "the next ask", asks);
    await page.keyboard.press("1");
  }
  const line = await until(() => readLog(irl.session).find((l) => l.type === "step" &&
    l.episode === decision.episode && l.step === decision.step), 8000, "the decision's step line in log.jsonl");
  const utteranceIds = (line.modalities || []).map((m) => m.utterance).filter((u) => u !== undefined);
  check(utteranceIds.includes(prediction.utterance), `log.jsonl's step line names no utterance ${prediction.utterance}: ${JSON.stringify(line.modalities)}`);
  check(actionName(hello, line.action) === action, `log.jsonl action ${line.action}, the page's decision ${action}`);

  // The utterance in the page's list; the person says what they meant.
  const listed = await t.waitIn(page, () => {
    const s = document.querySelector(".utt select[data-utterance]");
    return s && { utterance: s.dataset.utterance, value: s.value };
  }, 5000, "the utterance in the list");
  if (prediction.label) check(listed.value === prediction.label, `the list proposes ${listed.value}, recognised ${prediction.label}`);
  const other = hello.actions.find((a) => a !== MEANT && a !== prediction.label);
  await page.select(".utt select[data-utterance]", other);
  await page.select(".utt select[data-utterance]", MEANT);
  const manifestFile = path.join(irl.session, "manifest.csv");
  const row = await until(() => {
    if (!fs.existsSync(manifestFile)) return null;
    const rows = parseCsv(fs.readFileSync(manifestFile, "utf8"));
    const found = rows.find((x) => (x.path || "").endsWith("0001.wav"));
    return found && found.class === MEANT && found;
  }, 5000, `manifest.csv's row of 0001.wav with class ${MEANT} after the correction`);
  t.log(`manifest row ${JSON.stringify(row)}`);
  const errors = await t.messages(page, "error");
  check(errors.length === 0, `the server refused: ${JSON.stringify(errors)}`);

  // The session's utterances are a bank.
  const config = path.join(t.tmp, "eval.yaml");
  fs.writeFileSync(config, [
    "environment: {plugin: cleaning_table}",
    "recognizer: {plugin: speech_docks}",
    `bank: ${manifestFile}`,
    "",
  ].join("\n"));
  const evaluated = await runCommand(t.irl, ["recognizer", "eval", config, "--split", "all", "--cache", path.join(t.tmp, "cache")],
                                     { cwd: t.tmp, timeoutMs: 40000 });
  check(evaluated.code === 0, `irl recognizer eval on the session's bank exited ${evaluated.code}:\n${evaluated.stdout}\n${evaluated.stderr}`);
  t.log(`irl recognizer eval: ${evaluated.stdout.trim().split("\n").slice(0, 3).join(" | ")}`);

  const latency = await page.evaluate(() => window.irlLive.latencies.filter((l) => l.kind === "speech"));
  check(latency.length >= 1, "no speech latency measured");
  console.log(`Live.Speech: end of utterance to decision: ${latency[0].ms.toFixed(1)} ms` +
              ` (recognised ${prediction.label} ${Number(prediction.confidence).toFixed(2)}, accepted ${fused.accepted})`);

  // A reload shows what the session holds: the utterance with what was heard and what the
  // person meant (still correctable), where the agent is, and the task.
  await page.reload({ waitUntil: "load" });
  await t.waitIn(page, () => window.irlLive && window.irlLive.hello && window.irlLive.connected, 15000,
                 "the reloaded page to connect");
  const restored = await t.waitIn(page, () => {
    const s = document.querySelector(".utt select[data-utterance]");
    const li = s && s.closest(".utt");
    return s && { utterance: s.dataset.utterance, value: s.value, state: li.querySelector(".utt-state").textContent,
                  empty: document.getElementById("utt-empty").hidden, stateText: document.getElementById("state").textContent,
                  task: document.getElementById("task-text").textContent };
  }, 5000, "the utterance listed again after the reload");
  t.log(`after the reload: ${JSON.stringify(restored)}`);
  check(restored.utterance === String(prediction.utterance) && restored.value === MEANT,
        `after the reload the list shows utterance ${restored.utterance} meant ${restored.value}, not ${prediction.utterance} ${MEANT}`);
  check(restored.state === (MEANT === prediction.label ? "confirmed" : `corrected to ${MEANT}`),
        `after the reload the utterance says "${restored.state}"`);
  check(restored.empty, "after the reload the list says it is empty");
  check(restored.stateText !== "–" && restored.stateText.length > 0, `after the reload the state is "${restored.stateText}"`);
  check(/goblet/.test(restored.task), `the task panel says "${restored.task}"`);
  await t.screenshot(page, "live-speech");
  const cut = await cutOff(page);
  check(cut.length === 0, `text cut off: ${cut.join("; ")}`);
});
