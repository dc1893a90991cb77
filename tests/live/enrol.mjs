// Live.Enrolment: a person enrols their voice through the page. "Enrol my voice" pauses
// the agent and asks for every class enrol_takes times; each take is a WAV sent as the
// microphone path sends one (an espeak-ng sentence of that class, made at test time),
// and the prompt moves on at every `enrolled`. After the last take the page sends
// enrol_done, the server trains speech_docks (adapt: templates) on the takes and the
// page says so. The session's manifest.csv holds the takes as the train split, each of
// the class asked for.
import fs from "node:fs";
import path from "node:path";
import { check, LiveTest, runCommand, sleep } from "./helper.mjs";

const test = new LiveTest("Enrolment");
// One sentence per class of configs/speech/sentences.yaml.
const SAY = {
  go_left: "move to the left", go_right: "move to the right", go_home: "go back home",
  grasp: "pick it up", place: "put it down", wipe: "wipe the table", abort: "stop everything",
};

await test.run(async (t) => {
  const wavs = {};
  for (const [label, text] of Object.entries(SAY)) {
    const raw = path.join(t.tmp, `${label}.raw.wav`);
    wavs[label] = path.join(t.tmp, `${label}.wav`);
    let r = await runCommand("espeak-ng", ["-v", "en-us", "-w", raw, text]);
    check(r.code === 0, `espeak-ng failed: ${r.stderr}`);
    // -R: without it sox dithers with a random seed, and the takes would differ per run.
    r = await runCommand("sox", ["-R", raw, "-r", "16000", "-c", "1", "-b", "16", wavs[label], "pad", "0.3", "0.3"]);
    check(r.code === 0, `sox failed: ${r.stderr}`);
  }
  const irl = await t.startIrl({
    overrides: ["feedback.modalities.speech.recognizer.adapt=templates", "live.pace=2"],
  });
  const browser = await t.launchBrowser();
  const page = await t.openPage(browser, irl);
  await t.waitIn(page, () => !document.getElementById("enrol-card").hidden, 10000, "the enrolment card");
  const takes = await page.evaluate(() => window.irlLive.enrolment.takes);
  check(takes === 4, `enrol_takes ${takes}, not 4`);
  await page.click("#enrol-voice");

  const classes = Object.keys(SAY);
  for (let i = 0; i < classes.length * takes; i += 1) {
    const asked = await t.waitIn(page, (n) => window.irlLive.enrolment.index === n &&
      document.getElementById("enrol-prompt").textContent, 10000, `the prompt of take ${i + 1}`, i);
    const label = classes[Math.floor(i / takes)];
    check(asked.includes(`“${label}”`) && asked.includes(`take ${(i % takes) + 1} of ${takes}`),
      `take ${i + 1}: the prompt says "${asked}", not ${label} take ${(i % takes) + 1}`);
    const bytes = [...fs.readFileSync(wavs[label])];
    await page.evaluate((b) => window.irlLive.sendRaw(new Uint8Array(b).buffer), bytes);
    await t.waitIn(page, (n) => window.irlLive.enrolment.index > n || !window.irlLive.enrolment.source,
      20000, `enrolled for take ${i + 1}`, i);
    if (i >= 8) await sleep(520);  // the session stores at most 10 at once, then 2 a second
  }
  const trained = await t.waitIn(page, () => window.irlLive.enrolment.trained[0], 60000, "enrol_trained");
  check(trained.takes === classes.length * takes, `trained on ${trained.takes} takes`);
  const prompt = await page.evaluate(() => document.getElementById("enrol-prompt").textContent);
  check(prompt.startsWith(`Learned your ${classes.length * takes} takes`), `the prompt says "${prompt}"`);
  const paused = await page.evaluate(() => window.irlLive.messages.filter((m) => m.type === "pace").pop());
  check(paused && paused.paused === true, `the agent was not paused: ${JSON.stringify(paused)}`);
  t.log(`enrolled ${trained.takes} takes, learned in ${trained.seconds.toFixed(2)} s`);
  await t.screenshot(page, "live-enrolment");

  // The session folder is a bank: the takes are the train split, each of its class.
  const rows = fs.readFileSync(path.join(irl.session, "manifest.csv"), "utf8").trim().split("\n").slice(1)
    .map((l) => l.split(","));
  const train = rows.filter((r) => r[4] === "train");
  check(train.length === classes.length * takes, `${train.length} train rows in manifest.csv`);
  for (const [k, r] of train.entries()) {
    check(r[1] === classes[Math.floor(k / takes)], `row ${k + 1} is of class ${r[1]}`);
    check(r[3] === String(k % takes), `row ${k + 1} is take ${r[3]}`);
  }
  console.log(`Live.Enrolment: ${trained.takes} takes enrolled and learned in ${trained.seconds.toFixed(2)} s`);
});
