// Live.Gestures: the camera modality in a real headless Chromium with no network.
//  2. MediaPipe Pose loads from the host only (every request off 127.0.0.1 is blocked
//     and counted; none may happen), on Chromium's fake camera, lite and then full
//     model; the fake picture has no person: the page says so and keeps running.
//     Prints the pose estimator's frames per second.
//  1. With the camera off, a recorded landmark stream is injected in MediaPipe's place
//     (window.irlLive.camera.inject): a go_left and a go_right recording of an unseen
//     subject from a small generated gesture bank, turned into world landmarks by the
//     inverse of the page's mapping. While the agent asks, each must reach gesture_gwr
//     as its bank's class (left stays left), be fused and decide the agent's step.
//     Prints the frame message size and gesture end -> decision latency.
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";
import { check, cutOff, LiveTest, readLog, runCommand, sleep, until } from "./helper.mjs";

const test = new LiveTest("Gestures", { watchdogMs: 230000 });
const bankTool = process.argv[4];
const require = createRequire(import.meta.url);
const poseSkeleton = require(path.join(test.source, "web", "pose_skeleton.js"));

/// The frame at which the gesturing hand is back at rest for good: the last frame more
/// than 0.3 shoulder widths (the recogniser's rest_distance) from its final position,
/// relative to the torso; the segmenter needs 12 more frames at rest to end the gesture.
function backAtRest(frames) {
  const J = (name) => poseSkeleton.JOINTS.indexOf(name);
  const rel = (f, hand) => {
    const w = Math.hypot(...[0, 1, 2].map((k) => f[4 * J("left_shoulder") + k] - f[4 * J("right_shoulder") + k]));
    return [0, 1, 2].map((k) => (f[4 * J(hand) + k] - f[4 * J("torso") + k]) / w);
  };
  let best = { index: 0, travel: -1 };
  for (const hand of ["left_hand", "right_hand"]) {
    const last = rel(frames[frames.length - 1], hand);
    let index = 0, travel = 0;
    frames.forEach((f, i) => {
      const d = Math.hypot(...rel(f, hand).map((v, k) => v - last[k]));
      travel = Math.max(travel, d);
      if (d > 0.3) index = i + 1;
    });
    if (travel > best.travel) best = { index, travel };
  }
  return best.index;
}

function readSkeletonCsv(file) {
  const lines = fs.readFileSync(file, "utf8").trim().split("\n").slice(1);
  const frames = [];
  for (const line of lines) {
    const [frame, joint, x, y, z, c] = line.split(",");
    const f = Number(frame), j = poseSkeleton.JOINTS.indexOf(joint);
    frames[f] ??= new Array(60).fill(0);
    frames[f].splice(4 * j, 4, Number(x), Number(y), Number(z), Number(c));
  }
  return frames;
}

await test.run(async (t) => {
  check(bankTool && fs.existsSync(bankTool), `usage: node gestures.mjs IRL SOURCE_DIR GESTURE_BANK_TOOL (got ${bankTool})`);
  const bank = path.join(t.tmp, "bank");
  const made = await runCommand(bankTool, ["--out", bank, "--subjects", "3", "--train-subjects", "2",
    "--takes", "2", "--threads", "1"], { timeoutMs: 60000 });
  check(made.code === 0, `the gesture bank tool failed: ${made.stderr}`);
  const manifest = fs.readFileSync(path.join(bank, "manifest.csv"), "utf8").trim().split("\n").slice(1)
    .map((l) => l.split(","));
  const pick = (cls) => manifest.find((r) => r[1] === cls && r[4] === "test");
  // The third gesture is cut by the hold button (the g key), released when the hand is
  // back at rest: the decision then does not wait for the segmenter's rest confirmation.
  const plays = [["go_left", false], ["go_right", false], ["go_left", true]]
    .map(([cls, hold]) => ({ cls, hold, file: path.join(bank, pick(cls)[0]) }));

  const irl = await t.startIrl({
    experiment: "experiments/live_gestures.yaml",
    overrides: [`feedback.modalities.gestures.bank=${path.join(bank, "manifest.csv")}`,
      "live.ask=always", "live.advice_window=30", "live.pace=0", "run.episodes=3"],
  });
  // MediaPipe's graph runs on the page's main thread (software WebGL here): a frame can
  // hold it for seconds, so the browser's protocol calls get more time.
  const browser = await t.launchBrowser({ protocolTimeout: 120000 });
  const offHost = [], served = new Map();
  const page = await t.openPage(browser, irl, {
    before: async (p) => {
      await p.setRequestInterception(true);
      p.on("request", (r) => {
        const url = new URL(r.url());
        if (url.protocol === "data:" || url.protocol === "blob:" || url.origin === irl.origin) return r.continue();
        offHost.push(r.url());
        return r.abort();
      });
      p.on("response", (r) => {
        const url = new URL(r.url());
        const below = `/${irl.token}/mediapipe/pose/`;  // the page's files live below its token
        if (url.pathname.startsWith(below)) served.set(url.pathname.slice(below.length), r.status());
      });
    },
  });
  const hello = await page.evaluate(() => window.irlLive.hello);
  const cam = hello.modalities.find((m) => m.source === "camera");
  check(cam && cam.name === "gestures", `hello has no camera modality: ${JSON.stringify(hello.modalities)}`);
  check(await page.$eval("#camera-card", (e) => !e.hidden), "the camera card is hidden");

  // 1. Injected landmark streams while the agent asks.
  const results = [];
  for (const play of plays) {
    const joints = readSkeletonCsv(play.file);
    const still = 21;  // 0.7 s standing still before and after
    const frames = [...Array(still).fill(joints[0]), ...joints, ...Array(still).fill(joints[joints.length - 1])]
      .map((j) => poseSkeleton.worldLandmarksFromSkeleton(j));
    const ask = await t.waitIn(page, () => {
      const msgs = window.irlLive.messages;
      const asks = msgs.filter((m) => m && m.type === "ask");
      const a = asks[asks.length - 1];
      return a && !msgs.some((m) => m && m.type === "decision" && m.episode === a.episode && m.step === a.step) && a;
    }, 20000, "the agent to ask");
    const played = await page.evaluate(async (fs_, gestureEnd, holdFrom) => {
      const key = (type) => document.dispatchEvent(new KeyboardEvent(type, { key: "g", bubbles: true }));
      // When the next decision arrives, on the page's clock.
      window.irlLive.decidedAt = null;
      window.irlLive.listeners.push((m) => {
        if (m.type === "decision" && window.irlLive.decidedAt === null) window.irlLive.decidedAt = performance.now();
      });
      const start = performance.now();
      let end = 0;
      for (let i = 0; i < fs_.length; i += 1) {
        const due = start + (i * 1000) / 30;
        while (performance.now() < due) await new Promise((r) => setTimeout(r, 2));
        if (i === holdFrom) key("keydown");
        window.irlLive.camera.inject(fs_[i]);
        if (i === gestureEnd) {
          if (holdFrom >= 0) key("keyup");
          end = performance.now();
        }
      }
      return { end, bytes: window.irlLive.camera.lastFrameBytes };
    }, frames, still + backAtRest(joints), play.hold ? still - 5 : -1);
    const round = await t.waitIn(page, (episode, step) => {
      const msgs = window.irlLive.messages;
      const d = msgs.find((m) => m && m.type === "decision" && m.episode === episode && m.step === step);
      const p = msgs.filter((m) => m && m.type === "prediction" && m.modality === "gestures").pop();
      const f = msgs.filter((m) => m && m.type === "fused").pop();
      return d && p && f && { decision: d, prediction: p, fused: f, at: window.irlLive.decidedAt };
    }, 20000, `the gesture's decision (${play.cls})`, ask.episode, ask.step);
    round.latencyMs = round.at - played.end;
    round.cls = play.cls;
    round.hold = play.hold;
    round.bytes = played.bytes;
    results.push(round);
    t.log(`${play.cls}: recognised ${round.prediction.label} ${round.prediction.confidence} ` +
          `(recognition ${(round.prediction.seconds * 1000).toFixed(0)} ms); fused ${round.fused.label} ` +
          `${round.fused.confidence.toFixed(2)} accepted ${round.fused.accepted}; action ${round.decision.action}; ` +
          (play.hold ? `hold button released with the hand back at rest -> decision ${round.latencyMs.toFixed(0)} ms`
            : `hand back at rest -> decision ${round.latencyMs.toFixed(0)} ms (0.4 s of it confirms the rest)`) +
          `; frame message ${round.bytes} bytes`);
    check(round.prediction.label === play.cls, `${play.cls} was recognised as ${round.prediction.label}`);
    const g = round.fused.modalities.find((m) => m.name === "gestures");
    check(g && g.label === play.cls, `the fusion saw gestures ${JSON.stringify(g)}`);
    if (round.fused.accepted) check(round.decision.advised, "accepted advice did not advise the decision");
  }
  await t.screenshot(page, "gestures-injected");
  const cut = await cutOff(page);
  check(cut.length === 0, `text cut off: ${cut.join("; ")}`);
  // The person says what gesture 2 meant (as for utterances): the bank's class changes,
  // what was recognised stays.
  await t.waitIn(page, () => document.querySelector('.utt select[data-gesture="2"]'), 5000, "gesture 2 in the list");
  await page.select('.utt select[data-gesture="2"]', "grasp");
  const state = await t.waitIn(page, () => {
    const s = document.querySelector('.utt[data-kind="gesture"] select[data-gesture="2"]');
    const text = s && s.parentNode.querySelector(".utt-state").textContent;
    return /corrected/.test(text) && text;
  }, 5000, "the page to show gesture 2 corrected");
  check(state === "corrected to grasp", `gesture 2's state: ${state}`);
  // 2. The real MediaPipe path on the fake camera, lite then full.
  const fps = {};
  // The full model too with IRL_LIVE_POSE_FULL=1 (minutes on a loaded machine).
  for (const model of process.env.IRL_LIVE_POSE_FULL ? ["0", "1"] : ["0"]) {
    await t.choose(page, `.cam-seg[data-model="${model}"]`);
    const state = await t.waitIn(page, () => ["running", "error"].includes(window.irlLive.camera.state) && window.irlLive.camera.state,
      60000, `MediaPipe (model ${model}) to load`);
    check(state === "running", `the camera did not start: ${await page.evaluate(() => window.irlLive.camera.error)}`);
    const c0 = await page.evaluate(() => ({ ...window.irlLive.camera }));
    const before = c0.results;
    const t0 = Date.now();
    await t.waitIn(page, (n) => window.irlLive.camera.results >= n + 2, 90000, "2 pose results", before);
    const c = await page.evaluate(() => ({ ...window.irlLive.camera }));
    fps[model === "0" ? "lite" : "full"] = ((c.results - before) / ((Date.now() - t0) / 1000));
    check(c.noPerson - c0.noPerson === c.results - before,
      `a person found in the fake camera's picture: ${c.noPerson - c0.noPerson} of ${c.results - before}`);
    check(c.framesSent > 0 && c.lastFrameBytes > 0, "no skeleton frames sent");
    const status = await page.$eval("#camera-status", (e) => e.textContent);
    check(/no person/.test(status), `the camera status says "${status}", not "no person"`);
    t.log(`model ${model}: ${c.results} results, ${fps[model === "0" ? "lite" : "full"].toFixed(1)} fps, status "${status}"`);
  }
  // Off before the screenshot: while MediaPipe runs, a frame holds the page for seconds.
  await t.choose(page, '.cam-seg[data-model="off"]');
  await t.waitIn(page, () => window.irlLive.camera.state === "off", 60000, "the camera to stop");
  await t.screenshot(page, "gestures-fake-camera");
  for (const f of ["pose_web.binarypb", "pose_solution_packed_assets.data", "pose_landmark_lite.tflite",
    ...(process.env.IRL_LIVE_POSE_FULL ? ["pose_landmark_full.tflite"] : [])])
    check(served.get(f) === 200, `MediaPipe's ${f} was not served by the host (${served.get(f)})`);
  check(served.get("pose_solution_simd_wasm_bin.wasm") === 200 || served.get("pose_solution_wasm_bin.wasm") === 200,
    `no MediaPipe wasm served: ${JSON.stringify([...served])}`);
  check(offHost.length === 0, `requests off the host: ${offHost.join(", ")}`);
  const errors = await t.messages(page, "error");
  check(errors.length === 0, `the server refused something: ${JSON.stringify(errors)}`);

  // The session's gesture bank: one skeleton CSV per gesture, listed with its label.
  const listed = await until(() => {
    const f = path.join(irl.session, "manifest_gestures.csv");
    return fs.existsSync(f) && fs.readFileSync(f, "utf8").trim().split("\n").length >= 4 && fs.readFileSync(f, "utf8");
  }, 5000, "manifest_gestures.csv");
  // Gesture 2 was corrected to grasp; what was recognised stays in `recognized`.
  check(/gestures\/0001\.csv,go_left,.*,go_left,/.test(listed) && /gestures\/0002\.csv,grasp,.*,go_right,/.test(listed) &&
    /gestures\/0003\.csv,go_left,.*,go_left,/.test(listed),
    `manifest_gestures.csv:\n${listed}`);
  const steps = readLog(irl.session).filter((l) => l.type === "step" && l.modalities.some((m) => m.gesture));
  check(steps.length >= 1, "no step line names a gesture");
  t.log(`pose fps: ${JSON.stringify(fps)} (headless chromium, software WebGL, 2 shared cores)`);
});
