// Live.Frames: at full pace (pace 0) the page receives the table view as JPEG frames;
// counts frames per second over a few seconds and prints it. The goal is 20 frames/s
// (the server draws at most 25); on 2 shared cores the full-pace agent, the frame
// thread and chromium compete, so the test fails only below a floor that means broken
// (8, or IRL_LIVE_MIN_FPS) and says when the goal was missed.
import os from "node:os";
import { LiveTest, check, sleep } from "./helper.mjs";

const test = new LiveTest("Frames");
const GOAL = 20;
const FLOOR = Number(process.env.IRL_LIVE_MIN_FPS || 8);

await test.run(async (t) => {
  const irl = await t.startIrl({
    overrides: ["live.paused=false", "live.pace=0", "run.episodes=100000", "feedback.probability=0"],
  });
  const browser = await t.launchBrowser();
  const page = await t.openPage(browser, irl);
  await t.waitIn(page, () => window.irlLive.framesReceived >= 3 && (window.irlLive.counts.step || 0) > 0,
                 10000, "frames and steps");
  const sample = () => page.evaluate(() => ({
    frames: window.irlLive.framesReceived, steps: window.irlLive.counts.step || 0, t: performance.now(),
  }));
  await sleep(500);
  const first = await sample();
  await sleep(4000);
  const last = await sample();
  const seconds = (last.t - first.t) / 1000;
  const fps = (last.frames - first.frames) / seconds;
  const sps = (last.steps - first.steps) / seconds;
  const image = await t.waitIn(page, () => {
    const img = document.querySelector("#frame");
    return img.complete && img.naturalWidth > 0 && { src: img.src, w: img.naturalWidth, h: img.naturalHeight };
  }, 5000, "a decoded table view in the page");
  t.log(`image ${image.src} ${image.w}x${image.h}`);
  check(image.src.startsWith("blob:") && image.w > 0 && image.h > 0, `the table view is not shown: ${JSON.stringify(image)}`);
  const done = await page.evaluate(() => window.irlLive.messages.some((m) => m && m.type === "done"));
  check(!done, "the session finished during the measurement");
  console.log(`Live.Frames: ${fps.toFixed(1)} frames/s received at full pace (${sps.toFixed(0)} step messages/s) over ${seconds.toFixed(1)} s`);
  await t.screenshot(page, "live-frames");
  if (fps < GOAL) console.log(`Live.Frames: below the goal of ${GOAL} frames/s (load average ${os.loadavg()[0].toFixed(1)})`);
  check(fps >= FLOOR, `${fps.toFixed(1)} frames/s, under the floor of ${FLOOR} (the goal is ${GOAL})`);
});
