// Live.HttpsOverTheNetwork: `irl live --bind` to the machine's own non-loopback address
// serves the page over HTTPS with a self-signed certificate made at start. The
// fingerprint irl live prints is the certificate's the server presents (read here over
// TLS), and the session folder holds that certificate; Chromium, told to trust that one
// key (--ignore-certificate-errors-spki-list, the key's SHA-256, not every error),
// loads the page as a secure context (so the microphone and camera are offered),
// connects over wss:// and has a key's advice decide; plain HTTP on that port gets no
// page. Exit 77 (skipped) on a machine with no non-loopback address.
import crypto from "node:crypto";
import fs from "node:fs";
import net from "node:net";
import os from "node:os";
import path from "node:path";
import tls from "node:tls";
import { LiveTest, bounded, check } from "./helper.mjs";

const address = Object.values(os.networkInterfaces()).flat()
  .find((i) => i && i.family === "IPv4" && !i.internal)?.address;
if (!address) {
  console.log("Live.HttpsOverTheNetwork: no non-loopback IPv4 address on this machine: skipped");
  process.exit(77);
}

const test = new LiveTest("Https");

/// The certificate the server at host:port presents.
function peerCertificate(host, port) {
  return new Promise((resolve, reject) => {
    const socket = tls.connect({ host, port, rejectUnauthorized: false }, () => {
      const cert = socket.getPeerX509Certificate();
      socket.end();
      resolve(cert);
    });
    socket.on("error", reject);
  });
}

/// What a plain HTTP request to host:port gets back (the raw bytes, within 3 s).
function plainHttp(host, port) {
  return new Promise((resolve) => {
    const socket = net.connect(port, host);
    const chunks = [];
    const done = () => { socket.destroy(); resolve(Buffer.concat(chunks).toString("latin1")); };
    socket.setTimeout(3000, done);
    socket.on("data", (d) => chunks.push(d));
    socket.on("end", done);
    socket.on("error", done);
    socket.write(`GET / HTTP/1.1\r\nHost: ${host}:${port}\r\nConnection: close\r\n\r\n`);
  });
}

await test.run(async (t) => {
  const irl = await t.startIrl({
    overrides: ["live.ask=always", "live.advice_window=40", "live.pace=0", "run.episodes=1000"],
    args: ["--bind", address],
  });
  check(irl.url.startsWith(`https://${address}:`), `irl live printed ${irl.url}, not an https:// URL on ${address}`);
  const printed = /SHA-256 fingerprint ([0-9A-F:]{95})/.exec(irl.stderr);
  check(printed, `irl live printed no SHA-256 fingerprint on stderr:\n${irl.stderr}`);
  const cert = await bounded(peerCertificate(address, irl.port), 10000, "the TLS handshake");
  check(cert.fingerprint256 === printed[1], `the server presents ${cert.fingerprint256}, irl live printed ${printed[1]}`);
  check(cert.checkIP(address) === address, `the certificate does not name ${address}: ${cert.subjectAltName}`);
  const saved = new crypto.X509Certificate(fs.readFileSync(path.join(irl.session, "certificate.pem")));
  check(saved.fingerprint256 === printed[1], `the session's certificate.pem is ${saved.fingerprint256}`);
  t.log(`certificate ${printed[1].slice(0, 23)}…, names ${cert.subjectAltName}`);
  const plain = await plainHttp(address, irl.port);
  check(!plain.includes("<!doctype") && !/^HTTP\/1\.[01] 200/.test(plain), `plain HTTP got a page: ${plain.slice(0, 120)}`);

  const spki = crypto.createHash("sha256")
    .update(cert.publicKey.export({ type: "spki", format: "der" })).digest("base64");
  const browser = await t.launchBrowser({ extraArgs: [`--ignore-certificate-errors-spki-list=${spki}`] });
  const page = await t.openPage(browser, irl);
  const context = await page.evaluate(() => ({
    secure: window.isSecureContext,
    media: typeof navigator.mediaDevices?.getUserMedia === "function",
    origin: location.origin,
  }));
  t.log(`page: ${JSON.stringify(context)}`);
  check(context.secure, "the page over HTTPS is no secure context");
  check(context.media, "the page over HTTPS is offered no getUserMedia");
  check(context.origin === `https://${address}:${irl.port}`, `the page's origin is ${context.origin}`);

  // A key's advice decides, over wss://.
  try {
    await t.waitIn(page, () => document.querySelector("#ask").dataset.asking === "true", 30000, "the ask prompt");
  } catch (error) {
    const seen = await page.evaluate(() => window.irlLive.messages.slice(-12).map((m) => JSON.stringify(m).slice(0, 160)));
    t.log(`the page's last messages:\n  ${seen.join("\n  ")}\nirl live's stderr:\n${irl.stderr}`);
    throw error;
  }
  const hello = await page.evaluate(() => window.irlLive.hello);
  await page.keyboard.press("3");
  const decision = await t.waitIn(page, () => window.irlLive.messages.find((m) => m && m.type === "decision"),
                                  15000, "the decision");
  check(decision.advised === true && decision.action === hello.actions[2] || decision.bypasses > 0,
        `the key's advice ${hello.actions[2]} did not decide: ${JSON.stringify(decision)}`);
  console.log(`Live.HttpsOverTheNetwork: https://${address} with a self-signed certificate, key advice decided ${decision.action}`);
});
