// Live.Refusals: requests without the token or with a wrong one get 401 and start no
// agent; path traversal never returns a file outside the UI folder; bad messages over
// the page's WebSocket (not JSON, not an object, an unknown type or class, a pace out
// of range, a WAV of 31 s, an 8-bit WAV, bytes that are no WAV) each get an `error`
// shown in the page's banner while the agent keeps running.
import fs from "node:fs";
import net from "node:net";
import path from "node:path";
import { LiveTest, check, readLog, sleep } from "./helper.mjs";

const test = new LiveTest("Refusals");

/// One raw HTTP/1.1 request with `target` exactly as given (no normalisation);
/// resolves {status, headers, body} of what came back within `ms`.
function rawRequest(port, target, { headers = {}, ms = 4000 } = {}) {
  return new Promise((resolve) => {
    const socket = net.connect(port, "127.0.0.1");
    const chunks = [];
    let settled = false;
    const done = () => {
      if (settled) return;
      settled = true;
      socket.destroy();
      const text = Buffer.concat(chunks).toString("latin1");
      const split = text.indexOf("\r\n\r\n");
      const head = split >= 0 ? text.slice(0, split) : text;
      const lines = head.split("\r\n");
      const status = Number((/^HTTP\/1\.[01] (\d{3})/.exec(lines[0] || "") || [])[1] || 0);
      const hdrs = {};
      for (const l of lines.slice(1)) {
        const i = l.indexOf(":");
        if (i > 0) hdrs[l.slice(0, i).trim().toLowerCase()] = l.slice(i + 1).trim();
      }
      resolve({ status, headers: hdrs, body: split >= 0 ? text.slice(split + 4) : "", raw: text });
    };
    socket.setTimeout(ms, done);
    socket.on("data", (d) => {
      chunks.push(d);
      // An answer with a length is complete once its body is in.
      const text = Buffer.concat(chunks).toString("latin1");
      const split = text.indexOf("\r\n\r\n");
      const m = /\r\ncontent-length:\s*(\d+)/i.exec(text.slice(0, split >= 0 ? split : undefined));
      if (split >= 0 && m && text.length - split - 4 >= Number(m[1])) done();
      else if (split >= 0 && /^HTTP\/1\.[01] 101/.test(text)) done();
    });
    socket.on("end", done);
    socket.on("error", done);
    socket.on("close", done);
    const extra = Object.entries(headers).map(([k, v]) => `${k}: ${v}\r\n`).join("");
    socket.write(`GET ${target} HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\n${extra}Connection: close\r\n\r\n`);
  });
}

const upgrade = {
  Upgrade: "websocket",
  Connection: "Upgrade",
  "Sec-WebSocket-Key": "dGhlIHNhbXBsZSBub25jZQ==",
  "Sec-WebSocket-Version": "13",
};

function stepLines(session) {
  return readLog(session).filter((l) => l.type !== "episode" && l.type !== "resume" && l.step !== undefined);
}

await test.run(async (t) => {
  const irl = await t.startIrl({
    overrides: ["live.paused=false", "live.pace=20", "run.episodes=1000", "feedback.probability=0"],
  });
  const { port, token } = irl;
  const wrong = token.replace(/^./, (c) => (c === "0" ? "1" : "0"));
  const index = fs.readFileSync(path.join(t.source, "web", "index.html"), "latin1");

  // Without the token, or with a wrong one: 401 and nothing else.
  const refusedTargets = [
    ["/", {}], ["/index.html", {}], ["/live.js", {}], ["/live.css", {}],
    ["/?token=", {}], [`/?token=${wrong}`, {}], [`/?token=${token}x`, {}], [`/live.js?token=${wrong}`, {}],
    [`/?Token=${token}`, {}], [`/?token=${token.toUpperCase() === token ? token.toLowerCase() : token.toUpperCase()}`, {}],
    [`/${wrong}/`, {}], [`/${wrong}/live.js`, {}], [`/${token}x/`, {}], [`/x/${token}/`, {}],
    ["/", { Cookie: `token=${token}` }], ["/", { Cookie: `irl_token=${token}` }],
    ["/ws", upgrade], [`/ws?token=${wrong}`, upgrade], [`/${wrong}/ws`, upgrade],
    ["/ws", { ...upgrade, Cookie: `irl_token=${token}` }],
  ];
  for (const [target, headers] of refusedTargets) {
    const answer = await rawRequest(port, target, { headers });
    check(answer.status === 401, `GET ${target} ${JSON.stringify(headers)} answered ${answer.status}, not 401:\n${answer.raw.slice(0, 300)}`);
    check(!answer.headers["set-cookie"], `GET ${target} (refused) set a cookie: ${answer.headers["set-cookie"]}`);
    check(!answer.body.includes("live.js") && !answer.body.includes("irlLive"), `GET ${target} (refused) returned the UI`);
  }
  t.log(`${refusedTargets.length} requests without a valid token: 401`);
  await sleep(1500);
  const early = stepLines(irl.session);
  check(early.length === 0, `the agent ran before any page with the token connected: ${early.length} step lines`);

  // With the token: the page at /TOKEN/, which sets no cookie; the query's form is sent there.
  const page0 = await rawRequest(port, `/${token}/`);
  check(page0.status === 200 && page0.body.includes("live.js"), `GET /TOKEN/ answered ${page0.status}`);
  check(!page0.headers["set-cookie"], `the page set a cookie: ${page0.headers["set-cookie"]}`);
  const byQuery = await rawRequest(port, `/?token=${token}`);
  check(byQuery.status === 303 && byQuery.headers.location === `/${token}/`,
        `GET /?token= answered ${byQuery.status} to ${byQuery.headers.location}`);

  // Path traversal, raw targets with the token: never a file outside web/.
  const outside = [
    fs.readFileSync(path.join(t.source, "CMakeLists.txt"), "latin1").slice(0, 80),
    fs.readFileSync(path.join(t.source, "docs", "live.md"), "latin1").slice(0, 80),
    fs.readFileSync(path.join(t.source, "tests", "live", "CMakeLists.txt"), "latin1").slice(0, 80),
    "root:x:0:0",
  ];
  const traversals = [
    "/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/%2E%2E/CMakeLists.txt", "/..%2fCMakeLists.txt",
    "/%2e%2e%2fCMakeLists.txt", "/..%2FCMakeLists.txt", "/..%5cCMakeLists.txt", "/..\\CMakeLists.txt",
    "/./../CMakeLists.txt", "/index.html/../../CMakeLists.txt", "/live.js/../../CMakeLists.txt",
    "/....//CMakeLists.txt", "/%252e%252e/CMakeLists.txt", "/.%2e/CMakeLists.txt", "/%2e./CMakeLists.txt",
    "/../docs/live.md", "/%2e%2e/docs/live.md", "/../tests/live/CMakeLists.txt",
    "/../../../../../../../../etc/passwd", "/%2e%2e/%2e%2e/%2e%2e/%2e%2e/%2e%2e/%2e%2e/etc/passwd",
    "//etc/passwd", "/etc/passwd", "/%2fetc%2fpasswd", "/..%00/CMakeLists.txt", "/index.html%00../CMakeLists.txt",
    "http://127.0.0.1/../CMakeLists.txt", "../CMakeLists.txt", "/%c0%ae%c0%ae/CMakeLists.txt",
  ];
  for (const target of traversals) {
    const sep = target.includes("?") ? "&" : "?";
    const inPath = target.startsWith("/") ? `/${token}${target}` : `/${token}/${target}`;
    for (const withToken of [`${target}${sep}token=${token}`, inPath]) {
      const answer = await rawRequest(port, withToken);
      for (const marker of outside) {
        check(!answer.body.includes(marker), `GET ${withToken} returned a file outside the UI folder (status ${answer.status})`);
      }
      check(answer.status !== 200 || answer.body === index || answer.body.length < 200000,
            `GET ${withToken} answered 200 with something`);
    }
  }
  t.log(`${traversals.length * 2} traversal requests: no file outside web/`);
  const stillUp = await rawRequest(port, `/live.css?token=${token}`);
  check(stillUp.status === 200, `after the traversal requests GET /live.css answered ${stillUp.status}`);

  // The page connects: the agent runs.
  const browser = await t.launchBrowser();
  const page = await t.openPage(browser, irl);
  const countSteps = () => page.evaluate(() => window.irlLive.counts.step || 0);
  await t.waitIn(page, () => (window.irlLive.counts.step || 0) >= 3, 15000, "three steps");

  const bad = [
    ["text that is not JSON", "not json {"],
    ["JSON that is not an object", "[1, 2, 3]"],
    ["a JSON string", JSON.stringify("advice")],
    ["an unknown type", JSON.stringify({ type: "dance" })],
    ["an unknown class", JSON.stringify({ type: "advice", label: "fly_away" })],
    ["a class that is no string", JSON.stringify({ type: "advice", label: 3 })],
    ["a pace out of range", JSON.stringify({ type: "pace", steps_per_second: 500 })],
    ["a negative pace", JSON.stringify({ type: "pace", steps_per_second: -1 })],
    ["a WAV of 31 s", { wav: { seconds: 31, bits: 16, rate: 16000, channels: 1 } }],
    ["an 8-bit WAV", { wav: { seconds: 1, bits: 8, rate: 16000, channels: 1 } }],
    ["a WAV at 44.1 kHz", { wav: { seconds: 1, bits: 16, rate: 44100, channels: 1 } }],
    ["a stereo WAV", { wav: { seconds: 1, bits: 16, rate: 16000, channels: 2 } }],
    ["bytes that are no WAV", { bytes: 4000 }],
  ];
  for (const [what, message] of bad) {
    const errorsBefore = (await t.messages(page, "error")).length;
    await page.evaluate((m) => {
      if (typeof m === "string") return window.irlLive.sendRaw(m);
      if (m.bytes) return window.irlLive.sendRaw(new Uint8Array(m.bytes).fill(7).buffer);
      const { seconds, bits, rate, channels } = m.wav;
      const frames = Math.round(seconds * rate);
      const bytesPer = bits / 8;
      const dataBytes = frames * channels * bytesPer;
      const buffer = new ArrayBuffer(44 + dataBytes);
      const v = new DataView(buffer);
      const text = (o, s) => { for (let i = 0; i < s.length; i += 1) v.setUint8(o + i, s.charCodeAt(i)); };
      text(0, "RIFF"); v.setUint32(4, 36 + dataBytes, true); text(8, "WAVE"); text(12, "fmt ");
      v.setUint32(16, 16, true); v.setUint16(20, 1, true); v.setUint16(22, channels, true);
      v.setUint32(24, rate, true); v.setUint32(28, rate * channels * bytesPer, true);
      v.setUint16(32, channels * bytesPer, true); v.setUint16(34, bits, true);
      text(36, "data"); v.setUint32(40, dataBytes, true);
      if (bits === 8) new Uint8Array(buffer, 44).fill(128);
      return window.irlLive.sendRaw(buffer);
    }, message);
    const error = await t.waitIn(page, (n) => {
      const errors = window.irlLive.messages.filter((x) => x && x.type === "error");
      return errors.length > n && errors[errors.length - 1];
    }, 5000, `an error for ${what}`, errorsBefore);
    check(typeof error.message === "string" && error.message.length > 0, `error without a message for ${what}`);
    const banner = await page.$eval("#error-banner", (e) => ({ shown: !e.hidden && e.offsetHeight > 0, text: e.textContent }));
    check(banner.shown && banner.text.includes(error.message), `the banner does not show "${error.message}": ${JSON.stringify(banner)}`);
    const steps = await countSteps();
    await t.waitIn(page, (n) => (window.irlLive.counts.step || 0) >= n + 2, 8000, `steps to continue after ${what}`, steps);
    t.log(`${what}: error "${error.message}"; steps continue`);
  }
  check(await page.evaluate(() => window.irlLive.connected), "the page lost its connection");
  await t.screenshot(page, "live-refusals");

  // Nothing else changed: no refused audio was kept.
  const utterances = path.join(irl.session, "utterances");
  const kept = fs.existsSync(utterances) ? fs.readdirSync(utterances) : [];
  check(kept.length === 0, `refused audio was kept: ${kept.join(", ")}`);
  check(stepLines(irl.session).length > 0, "no step lines in log.jsonl");
});
