// Live.OtherLocalPagesAreRefused: a page served by another local server (another port
// of 127.0.0.1, as any dev server or notebook would be), opened in the same browser
// after the session's own page, cannot open the session's WebSocket, even knowing the
// token: the upgrade is refused (403) because its Origin is not the session page's, so
// it never reads `hello` nor has advice or a pace change accepted. The other server
// never receives the token: the session sets no cookie, which the browser would send it
// (cookies do not tell ports apart). The session's own page, reloaded, still connects.
import http from "node:http";
import { LiveTest, check, sleep } from "./helper.mjs";

const test = new LiveTest("Origin");

await test.run(async (t) => {
  const irl = await t.startIrl({ overrides: ["live.paused=true", "run.episodes=1000", "feedback.probability=0"] });
  const browser = await t.launchBrowser();
  const own = await t.openPage(browser, irl, { label: "own page" });

  // The other local page: it tries the session's socket, with and without the token.
  const attack = `<!doctype html><title>other</title><script>
    window.report = [];
    for (const q of ["/ws", "/ws?token=${irl.token}", "/${irl.token}/ws"]) {
      const ws = new WebSocket("ws://127.0.0.1:${irl.port}" + q);
      ws.onopen = () => { report.push("open" + q.length); ws.send(JSON.stringify({type: "pace", paused: false})); };
      ws.onmessage = (m) => report.push("message " + String(m.data).slice(0, 40));
      ws.onerror = () => report.push("error");
      ws.onclose = (e) => report.push("close " + e.code);
    }
  </script>`;
  const heard = [];  // every request the other server receives, with its headers
  const server = http.createServer((req, res) => {
    heard.push(`${req.url} ${JSON.stringify(req.headers)}`);
    res.writeHead(200, { "content-type": "text/html" });
    res.end(attack);
  });
  await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
  try {
    const other = await browser.newPage();
    await other.goto(`http://127.0.0.1:${server.address().port}/`, { waitUntil: "load" });
    // Each socket is refused (closes) or, were the check missing, gets its hello.
    await t.waitIn(other, () => window.report.filter((r) => r.startsWith("close") || r.startsWith("message")).length >= 3,
                   10000, "the other page's three sockets to close or be answered");
    const report = await other.evaluate(() => window.report);
    t.log("other local page:", JSON.stringify(report));
    check(!report.some((r) => r.startsWith("open") || r.startsWith("message")),
          `the other local page opened the session's socket: ${JSON.stringify(report)}`);
    check(heard.length > 0, "the other local server heard no request");
    const leak = heard.filter((h) => h.includes(irl.token));
    check(leak.length === 0, `the other local server received the session's token: ${leak.join("; ")}`);
  } finally {
    server.close();
  }
  // The session is as it was: still paused (the other page's "play" never arrived).
  await sleep(300);
  const paused = await own.evaluate(() =>
    window.irlLive.messages.filter((m) => m && m.type === "pace").map((m) => m.paused));
  check(paused.every((p) => p === true), `the pace changed: ${JSON.stringify(paused)}`);
  await own.reload({ waitUntil: "load" });
  await t.waitIn(own, () => window.irlLive && window.irlLive.hello && window.irlLive.connected, 15000,
                 "the own page, reloaded, to connect again");
});
