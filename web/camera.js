// irl live, the camera (docs/gestures.md): MediaPipe Pose runs on the webcam's picture in
// this page, its world landmarks become the skeleton format's 15 joints
// (pose_skeleton.js), and every frame goes to the server as a `skeleton` message, which
// segments and recognises the gestures. MediaPipe's files are served by the host
// (/mediapipe/pose/...): nothing is fetched from elsewhere. The picture, the skeleton
// over it, and the last gesture's label and confidence are drawn on one canvas.
"use strict";

(() => {
  const $ = (id) => document.getElementById(id);
  const live = window.irlLive;
  const map = window.irlPoseSkeleton;
  if (!live || !map) return;

  // Bones to draw, by landmark index (a subset of MediaPipe's POSE_CONNECTIONS).
  const BONES = [[11, 12], [11, 13], [13, 15], [12, 14], [14, 16], [11, 23], [12, 24], [23, 24],
    [23, 25], [25, 27], [24, 26], [26, 28], [7, 8]];
  const FPS_WINDOW = 30;

  // What the tests read.
  const camera = {
    state: "off",         // off | loading | running | error
    model: null,          // 0 lite, 1 full
    error: null,
    results: 0,           // MediaPipe results (or injected frames) handled
    noPerson: 0,          // of which without a person
    framesSent: 0,
    lastFrameBytes: 0,
    fps: 0,               // results per second, over the last 30
    gesture: null,        // {label, confidence, gesture} of the last recognised gesture
    gesturing: false,
    held: false,          // the hold button (or the g key) is down
    filesLoaded: [],      // MediaPipe files asked for through locateFile
    // Test hook: one frame of landmarks as MediaPipe would report it, through the same path.
    // Without image landmarks the skeleton is drawn from the world ones, front view.
    inject: (world, image) => handleResults({ poseWorldLandmarks: world,
      poseLandmarks: image ?? (Array.isArray(world) ? world.map((p) => p && ({ x: 0.5 + p.x / 2.2, y: 0.5 + p.y / 2.2, visibility: p.visibility })) : null),
      image: null }),
  };
  live.camera = camera;

  const ui = {
    card: $("camera-card"), status: $("camera-status"), video: $("camera-video"),
    canvas: $("camera-canvas"), segs: Array.from(document.querySelectorAll(".cam-seg")),
    hold: $("gesture-hold"),
  };
  const ctx = ui.canvas.getContext("2d");
  let pose = null, stream = null, running = false, cameraName = null, times = [], lastT = 0;
  let generation = 0;  // one frame loop at a time: a loop of an earlier start ends

  function onHello(m) {
    const cam = (m.modalities || []).find((x) => x.source === "camera");
    cameraName = cam ? cam.name : null;
    ui.card.hidden = !cameraName;
  }
  // The hello may have come before this script ran.
  if (live.hello) onHello(live.hello);
  live.listeners.push((m) => {
    if (m.type === "hello") {
      onHello(m);
    } else if (m.type === "gesture_begin") {
      camera.gesturing = true;
      draw(null);
    } else if (m.type === "prediction" && m.modality === cameraName) {
      camera.gesturing = false;
      camera.gesture = { label: m.label ?? null, confidence: Number(m.confidence) || 0, gesture: m.gesture };
      draw(null);
    }
  });

  for (const seg of ui.segs) seg.addEventListener("click", () => choose(seg.dataset.model));

  // Held while gesturing: the server cuts the gesture from the press to the release
  // (docs/gestures.md, "Segmentation"), without waiting for the hand to rest.
  function hold(down) {
    if (down === camera.held || !cameraName) return;
    camera.held = down;
    ui.hold.classList.toggle("recording", down);
    live.sendRaw(JSON.stringify({ type: "gesture_hold", down }));
  }
  ui.hold.addEventListener("pointerdown", (event) => {
    event.preventDefault();
    ui.hold.setPointerCapture(event.pointerId);
    hold(true);
  });
  for (const type of ["pointerup", "pointercancel", "lostpointercapture"]) {
    ui.hold.addEventListener(type, () => hold(false));
  }
  document.addEventListener("keydown", (event) => {
    if (event.key !== "g" || event.repeat || event.ctrlKey || event.metaKey || event.altKey ||
        live.typing(event.target)) return;
    event.preventDefault();
    hold(true);
  });
  document.addEventListener("keyup", (event) => { if (event.key === "g") hold(false); });
  window.addEventListener("blur", () => hold(false));

  function setStatus(text) { ui.status.textContent = text; }

  async function choose(model) {
    for (const seg of ui.segs) seg.setAttribute("aria-pressed", String(seg.dataset.model === model));
    if (model === "off") return stop();
    await start(Number(model));
  }

  function loadScript(src) {
    return new Promise((resolve, reject) => {
      if (window.Pose) return resolve();
      const s = document.createElement("script");
      s.src = src;
      s.onload = () => resolve();
      s.onerror = () => reject(new Error(`cannot load ${src}`));
      document.head.append(s);
    });
  }

  async function start(model) {
    stop();
    camera.state = "loading";
    camera.model = model;
    camera.error = null;
    setStatus("loading the pose model…");
    try {
      await loadScript("mediapipe/pose/pose.js");
      // One graph for the page's life: switching the camera off and on, or the model,
      // reuses it (closing a graph while a frame is in it can hold the page).
      if (!pose) {
        pose = new window.Pose({
          locateFile: (file) => { camera.filesLoaded.push(file); return `mediapipe/pose/${file}`; },
        });
        pose.onResults(handleResults);
      }
      pose.setOptions({ modelComplexity: model, smoothLandmarks: true, selfieMode: false,
        minDetectionConfidence: 0.5, minTrackingConfidence: 0.5 });
      await pose.initialize();
      stream = await navigator.mediaDevices.getUserMedia({ video: { width: 640, height: 480 }, audio: false });
      ui.video.srcObject = stream;
      await ui.video.play();
      camera.state = "running";
      running = true;
      setStatus("looking for a person…");
      loop(++generation);
    } catch (e) {
      camera.state = "error";
      camera.error = String(e && e.message ? e.message : e);
      setStatus(`camera: ${camera.error}`);
    }
  }

  function stop() {
    running = false;
    camera.state = "off";
    setStatus("camera off");
    if (stream) for (const track of stream.getTracks()) track.stop();
    stream = null;
  }

  async function loop(mine) {
    while (running && pose && mine === generation) {
      if (ui.video.readyState >= 2) {
        try {
          await pose.send({ image: ui.video });
        } catch (e) {
          camera.error = String(e && e.message ? e.message : e);
        }
      }
      await new Promise((r) => requestAnimationFrame(r));
    }
  }

  function handleResults(results) {
    camera.results += 1;
    const now = performance.now();
    times.push(now);
    if (times.length > FPS_WINDOW) times.shift();
    camera.fps = times.length > 1 ? (1000 * (times.length - 1)) / (times[times.length - 1] - times[0]) : 0;
    const world = results.poseWorldLandmarks;
    const person = Array.isArray(world) && world.length >= 33;
    if (!person) camera.noPerson += 1;
    const joints = map.skeletonFromWorldLandmarks(person ? world : null);
    // The server refuses a frame not later than the last: results can share a timestamp.
    lastT = Math.max(now / 1000, lastT + 0.001);
    const text = JSON.stringify({ type: "skeleton", t: lastT, joints });
    if (live.sendRaw(text)) {
      camera.framesSent += 1;
      camera.lastFrameBytes = text.length;
    }
    if (camera.state === "running")
      setStatus(person ? `tracking · ${camera.fps.toFixed(1)} fps` : `no person · ${camera.fps.toFixed(1)} fps`);
    draw(results);
  }

  let lastResults = null;
  function draw(results) {
    if (results) lastResults = results;
    const r = lastResults;
    const w = ui.canvas.width, h = ui.canvas.height;
    ctx.fillStyle = "#111";
    ctx.fillRect(0, 0, w, h);
    if (r && r.image) ctx.drawImage(r.image, 0, 0, w, h);
    const image = r && r.poseLandmarks;
    if (Array.isArray(image) && image.length >= 33) {
      ctx.lineWidth = 4;
      ctx.strokeStyle = "#4dd0e1";
      for (const [a, b] of BONES) {
        const p = image[a], q = image[b];
        if (!p || !q || (p.visibility ?? 1) < map.MIN_VISIBILITY || (q.visibility ?? 1) < map.MIN_VISIBILITY) continue;
        ctx.beginPath();
        ctx.moveTo(p.x * w, p.y * h);
        ctx.lineTo(q.x * w, q.y * h);
        ctx.stroke();
      }
      ctx.fillStyle = "#ffca28";
      for (const i of [0, 15, 16]) {
        const p = image[i];
        if (!p) continue;
        ctx.beginPath();
        ctx.arc(p.x * w, p.y * h, 6, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
    ctx.font = "bold 22px sans-serif";
    ctx.fillStyle = "#fff";
    const g = camera.gesture;
    const caption = camera.gesturing ? "gesture…" : g ? `${g.label ?? "no label"} ${g.confidence.toFixed(2)}` : "";
    if (caption) ctx.fillText(caption, 14, 32);
  }
})();
