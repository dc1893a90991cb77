// irl live: the page through which a person advises the agent (docs/live.md).
// It speaks the WebSocket protocol of docs/live.md: JSON text messages both ways,
// JPEG frames of the table view from the server, RIFF WAV utterances to it.
// Plain script, no build step; the server's Content-Security-Policy allows only
// this file and live.css, so nothing here is inline in the HTML.
"use strict";

(() => {
  const SAMPLE_RATE = 16000;
  const MAX_UTTERANCE_SECONDS = 30;
  const STREAM_BLOCK_SAMPLES = 640;  // 40 ms: a block of audio sent while the person speaks
  const MESSAGES_KEPT = 500;
  const PACE_MIN = 0.5;
  const PACE_MAX = 50;
  const SLIDER_MAX = 1000;
  const CURVE_AVERAGE = 10;

  const $ = (id) => document.getElementById(id);

  // What the tests read (and a person may inspect in the console).
  const irlLive = {
    messages: [],        // the last 500 text messages received, parsed
    counts: {},          // text messages received since the page loaded, by type
    sentUtterances: [],  // [{bytes, sha256}] of every WAV sent, in order
    framesReceived: 0,
    connected: false,
    latencies: [],       // [{kind: "key" | "speech", label, episode, step, ms, advised}]
    mic: { mode: "off", ready: false, recording: false, samples: 0, level: -100, error: null },
    hello: null,
    sendRaw: (data) => send(data),
    typing: (target) => typing(target),  // a key pressed into a form field (camera.js)
    listeners: [],       // functions told every parsed text message (camera.js)
  };
  window.irlLive = irlLive;

  const ui = {
    experiment: $("experiment"), point: $("point"),
    episode: $("episode"), step: $("step"), ret: $("return"),
    connection: $("connection"), connectionText: $("connection-text"),
    errorBanner: $("error-banner"), errorText: $("error-text"), errorCount: $("error-count"),
    errorClose: $("error-close"), doneBanner: $("done-banner"), doneText: $("done-text"),
    frame: $("frame"), frameEmpty: $("frame-empty"),
    state: $("state"), action: $("action"), advised: $("advised"), bypasses: $("bypasses"),
    lastStep: $("last-step"),
    pace: $("pace"), paceValue: $("pace-value"), play: $("play"), stepOnce: $("step-once"),
    finish: $("finish"), fullPace: $("full-pace"),
    ask: $("ask"), askText: $("ask-text"), askSeconds: $("ask-seconds"), askBar: $("ask-bar"),
    classes: $("classes"),
    micCard: document.querySelector(".mic"), micStatus: $("mic-status"), talk: $("talk"),
    meterBar: $("meter-bar"), segs: Array.from(document.querySelectorAll(".seg")),
    predictions: $("predictions"),
    fused: $("fused"), fusedLabel: $("fused-label"), fusedVerdict: $("fused-verdict"),
    fusedBar: $("fused-bar"), thetaMark: $("theta-mark"), fusedDetail: $("fused-detail"),
    curve: $("curve"), utterances: $("utterances"), uttEmpty: $("utt-empty"),
    theta: $("theta"), modalities: $("modalities"), fps: $("fps"),
    taskEnvironment: $("task-environment"), taskText: $("task-text"), taskParams: $("task-params"),
  };

  const session = {
    actions: [],
    modalities: [],
    thetaMin: null,
    episodes: null,
    maxSteps: null,
    curve: [],
    paused: false,
    pace: null,
    done: false,
    asking: null,          // {episode, step, window, deadline}
    pendingKey: null,      // {t, label}: a key or button waiting for its decision
    pendingSpeech: null,   // {t, label}: an utterance's end waiting for its decision
    predictionCards: new Map(),
    recordings: new Map(), // "utterance:N" or "gesture:N" -> {li, select, label, state}
    pendingUtterances: [], // list items of utterances sent and not yet recognised
  };

  // ---------------------------------------------------------------- connection

  let socket = null;
  let retryDelay = 500;

  // The page lives at /TOKEN/: the socket is its neighbour /TOKEN/ws, so the token
  // travels in the address (there is no cookie: docs/live.md, Security).
  function socketUrl() {
    const url = new URL("ws", location.href);
    url.protocol = location.protocol === "https:" ? "wss:" : "ws:";
    url.hash = "";
    return url.href;
  }

  function connect() {
    setConnection("connecting", "connecting");
    const ws = new WebSocket(socketUrl());
    ws.binaryType = "blob";
    socket = ws;
    ws.onopen = () => {
      retryDelay = 500;
      irlLive.connected = true;
      setConnection("open", "connected");
    };
    ws.onmessage = (event) => {
      if (typeof event.data === "string") receiveText(event.data);
      else receiveFrame(event.data);
    };
    ws.onclose = (event) => {
      if (socket !== ws) return;
      irlLive.connected = false;
      socket = null;
      setControlsEnabled(false);
      // 1001 "going away": irl live stopped (Ctrl-C, a signal). A session that runs
      // again (--resume) has another address and token: this tab has nothing to wait for.
      if (session.done || event.code === 1001) {
        setConnection("closed", session.done ? "session ended" : "session ended: irl live stopped");
        endAsk("The session has ended.");
        return;
      }
      setConnection("closed", "reconnecting…");
      setTimeout(connect, retryDelay);
      retryDelay = Math.min(retryDelay * 2, 8000);
    };
  }

  function send(data) {
    if (!socket || socket.readyState !== WebSocket.OPEN) return false;
    socket.send(data);
    return true;
  }

  function sendJson(message) {
    return send(JSON.stringify(message));
  }

  function setConnection(state, text) {
    ui.connection.dataset.state = state;
    ui.connectionText.textContent = text;
  }

  // ---------------------------------------------------------------- frames

  // The latest frame is shown; one loads at a time, and a frame that arrives meanwhile
  // waits in `queued` (replaced by any newer one). A frame's blob URL is revoked once
  // the next frame is on screen, or at once if it never gets there.
  let shownUrl = null;
  let loadingUrl = null;
  let queued = null;
  let fpsWindow = [];

  function receiveFrame(blob) {
    irlLive.framesReceived += 1;
    const now = performance.now();
    fpsWindow.push(now);
    while (fpsWindow.length && now - fpsWindow[0] > 2000) fpsWindow.shift();
    if (loadingUrl) {
      queued = blob;
      return;
    }
    loadFrame(blob);
  }

  function loadFrame(blob) {
    loadingUrl = URL.createObjectURL(blob.type ? blob : new Blob([blob], { type: "image/jpeg" }));
    ui.frame.src = loadingUrl;
  }

  function frameSettled(ok) {
    if (ok) {
      if (shownUrl) URL.revokeObjectURL(shownUrl);
      shownUrl = loadingUrl;
      ui.frameEmpty.hidden = true;
    } else if (loadingUrl) {
      URL.revokeObjectURL(loadingUrl);
    }
    loadingUrl = null;
    if (queued) {
      const next = queued;
      queued = null;
      loadFrame(next);
    }
  }

  ui.frame.addEventListener("load", () => frameSettled(true));
  ui.frame.addEventListener("error", () => frameSettled(false));

  // ---------------------------------------------------------------- messages

  function receiveText(text) {
    let message;
    try {
      message = JSON.parse(text);
    } catch {
      remember(text);
      return;
    }
    remember(message);
    if (!message || typeof message !== "object") return;
    const type = String(message.type);
    irlLive.counts[type] = (irlLive.counts[type] || 0) + 1;
    const handler = handlers[message.type];
    if (handler) handler(message);
    for (const listener of irlLive.listeners) listener(message);
  }

  // The task panel: the environment's description and its parameters (the rewards).
  function showTask(task) {
    if (!task || typeof task !== "object") return;
    ui.taskEnvironment.textContent = String(task.environment ?? "");
    ui.taskText.textContent = String(task.text ?? "");
    const rows = (Array.isArray(task.params) ? task.params : []).map((p) => {
      const row = document.createElement("div");
      const dt = document.createElement("dt");
      dt.textContent = String(p.name ?? "");
      const dd = document.createElement("dd");
      dd.textContent = String(p.value ?? "");
      row.title = String(p.doc ?? "");
      row.append(dt, dd);
      return row;
    });
    ui.taskParams.replaceChildren(...rows);
  }

  function remember(message) {
    irlLive.messages.push(message);
    if (irlLive.messages.length > MESSAGES_KEPT) {
      irlLive.messages.splice(0, irlLive.messages.length - MESSAGES_KEPT);
    }
  }

  const handlers = {
    hello(m) {
      irlLive.hello = m;
      session.actions = Array.isArray(m.actions) ? m.actions.map(String) : [];
      session.modalities = Array.isArray(m.modalities) ? m.modalities : [];
      session.thetaMin = typeof m.theta_min === "number" ? m.theta_min : null;
      // Frames of 20 ms: live.vad_end seconds of quiet end an utterance.
      if (typeof m.vad_end === "number" && m.vad_end > 0) VAD.hangoverFrames = Math.max(1, Math.round(m.vad_end / 0.02));
      irlLive.vadEndFrames = VAD.hangoverFrames;
      // The recogniser decodes while the person speaks: the audio goes in blocks.
      session.speechStream = m.speech_stream === true;
      session.episodes = m.episodes ?? null;
      session.maxSteps = m.max_steps ?? null;
      session.curve = curveFrom(m.curve);
      ui.experiment.textContent = m.experiment ?? "";
      const sessionName = String(m.session ?? "").replace(/\/+$/, "").split("/").pop();
      ui.point.textContent = [m.point, sessionName && `session ${sessionName}`].filter(Boolean).join(" · ");
      ui.point.title = String(m.session ?? "");
      document.title = `irl live · ${m.experiment ?? ""}`;
      ui.theta.textContent = session.thetaMin ?? "–";
      ui.modalities.textContent = session.modalities.map((x) => `${x.name} (${x.source})`).join(", ") || "–";
      showTask(m.task);
      buildClasses();
      buildPredictionCards();
      setTheta();
      showPace(m.pace, m.paused);
      setControlsEnabled(!session.done);
      const done = Number(m.episodes_done ?? session.curve.length) || 0;
      if (done) ui.episode.textContent = countOf(done, session.episodes);
      drawCurve();
      // What the session holds (a reload, a resumed session, a second page): its
      // recordings, still correctable, and where the agent is.
      for (const r of Array.isArray(m.recordings) ? m.recordings : []) {
        const kind = r.kind === "gesture" ? "gesture" : "utterance";
        addRecording(r, kind, { restored: true });
        if (r.enrolled) handlers.enrolled({ [kind]: r[kind], label: r.meant });
        else if (r.corrected) handlers.corrected({ [kind]: r[kind], label: r.meant });
      }
      const last = [m.last_decision, m.last_step].filter((x) => x && typeof x === "object");
      last.sort((a, b) => (a.episode - b.episode) || (a.step - b.step) || (a.type === "decision" ? -1 : 1));
      for (const x of last) if (x.type === "decision" || x.type === "step") handlers[x.type](x);
      // A page that connects while the agent waits for advice.
      const open = m.ask ?? m.asking;
      if (open && typeof open === "object") {
        handlers.ask(open);
      } else {
        endAsk();
      }
    },

    ask(m) {
      const seconds = Number(m.window) || 0;
      const left = typeof m.remaining === "number" ? Math.min(m.remaining, seconds) : seconds;
      session.asking = {
        episode: m.episode, step: m.step, window: seconds,
        deadline: performance.now() + left * 1000,
      };
      ui.ask.dataset.asking = "true";
      ui.askText.textContent = "The agent asks: what should it do?";
      tickAsk();
    },

    decision(m) {
      const now = performance.now();
      if (session.asking && session.asking.episode === m.episode && session.asking.step === m.step) {
        endAsk();
      }
      for (const [kind, key] of [["key", "pendingKey"], ["speech", "pendingSpeech"]]) {
        const pending = session[key];
        if (!pending) continue;
        irlLive.latencies.push({
          kind, label: pending.label, episode: m.episode, step: m.step,
          ms: now - pending.t, advised: Boolean(m.advised), action: m.action,
        });
        session[key] = null;
      }
      later.decision = m;
      later.text.set(ui.state, m.state ?? "–");
      later.text.set(ui.action, m.action ?? "–");
      later.text.set(ui.step, countOf(m.step, session.maxSteps));
      later.text.set(ui.episode, countOf(m.episode, session.episodes));
      schedule();
    },

    step(m) {
      const reward = formatNumber(m.reward);
      const end = m.failed ? " · failed, the episode ends" : m.terminal ? " · the episode ends" : "";
      later.text.set(ui.episode, countOf(m.episode, session.episodes));
      later.text.set(ui.step, countOf(m.step, session.maxSteps));
      later.text.set(ui.ret, formatNumber(m.return));
      if (m.state !== undefined) later.text.set(ui.state, m.state);
      later.text.set(ui.lastStep, `${m.action ?? "?"} → reward ${reward}${end}`);
      schedule();
    },

    episode(m) {
      // An episode cut at its step limit may have asked for the action it bootstraps
      // on, never executed: no decision answers that ask, the episode's end does.
      if (session.asking && session.asking.episode === m.episode) endAsk();
      session.curve.push(Number(m.return));
      const verdict = m.success ? "reached the goal" : m.failure ? "failed" : "cut off";
      later.text.set(ui.lastStep, `episode ${m.episode}: return ${formatNumber(m.return)} in ${m.steps} steps, ${verdict}`);
      later.text.set(ui.ret, formatNumber(m.return));
      later.curve = true;
      schedule();
    },

    prediction(m) {
      showPrediction(m);
      if (m.utterance !== undefined && m.utterance !== null) addRecording(m, "utterance");
      if (m.gesture !== undefined && m.gesture !== null) addRecording(m, "gesture");
    },

    fused(m) {
      showFused(m);
    },

    corrected(m) {
      const kind = m.gesture !== undefined && m.gesture !== null ? "gesture" : "utterance";
      const entry = session.recordings.get(`${kind}:${m[kind]}`);
      if (!entry) return;
      entry.select.value = m.label;
      const changed = m.label !== entry.label;
      entry.li.classList.toggle("corrected", changed);
      entry.state.textContent = changed ? `corrected to ${m.label}` : "confirmed";
    },

    // An enrolment take (enrol.js asks for them): of the class asked for, no advice.
    enrolled(m) {
      const kind = m.gesture !== undefined && m.gesture !== null ? "gesture" : "utterance";
      const entry = session.recordings.get(`${kind}:${m[kind]}`);
      if (!entry) return;
      entry.select.value = m.label;
      entry.li.classList.add("enrolled");
      entry.state.textContent = `enrolment take of ${m.label}`;
    },

    pace(m) {
      showPace(m.steps_per_second, m.paused);
    },

    error(m) {
      const message = String(m.message ?? "refused");
      showError(message);
      // Refused or unrecognised audio: the oldest utterance still waiting will not come.
      if (/audio|utterance/i.test(message) && session.pendingUtterances.length) {
        session.pendingUtterances.shift().remove();
        ui.uttEmpty.hidden = ui.utterances.children.length > 0;
      }
      if (/audio|utterance/i.test(message) && session.pendingSpeech) session.pendingSpeech = null;
    },

    done(m) {
      session.done = true;
      endAsk();
      ui.doneText.textContent = `All ${m.episodes ?? session.episodes ?? ""} episodes are run.`;
      ui.doneBanner.hidden = false;
      setControlsEnabled(false);
    },
  };

  // Steps can come by the hundred per second (full pace): what they change on screen
  // is drawn once per animation frame (or after 120 ms in a hidden tab), the latest
  // value winning.
  const later = { text: new Map(), decision: null, curve: false, scheduled: false };

  function schedule() {
    if (later.scheduled) return;
    later.scheduled = true;
    requestAnimationFrame(flush);
    setTimeout(flush, 120);
  }

  function flush() {
    if (!later.scheduled) return;
    later.scheduled = false;
    for (const [el, text] of later.text) if (el.textContent !== text) el.textContent = text;
    later.text.clear();
    if (later.decision) {
      showAdvised(later.decision);
      markExecuted(later.decision.action);
      later.decision = null;
    }
    if (later.curve) {
      later.curve = false;
      drawCurve();
    }
  }

  function curveFrom(curve) {
    if (!Array.isArray(curve)) return [];
    return curve.map((c) => (typeof c === "object" && c !== null ? Number(c.return) : Number(c)));
  }

  function countOf(value, total) {
    if (value === undefined || value === null) return "–";
    return total ? `${value} / ${total}` : String(value);
  }

  function formatNumber(x) {
    if (typeof x !== "number" || !Number.isFinite(x)) return "–";
    return Math.abs(x) >= 100 ? x.toFixed(0) : x.toFixed(2);
  }

  // ---------------------------------------------------------------- errors

  let errorTimer = null;
  let errorRepeat = 0;

  function showError(message) {
    errorRepeat = !ui.errorBanner.hidden && ui.errorText.textContent === message ? errorRepeat + 1 : 1;
    ui.errorText.textContent = message;
    ui.errorCount.textContent = errorRepeat > 1 ? `×${errorRepeat}` : "";
    ui.errorBanner.hidden = false;
    clearTimeout(errorTimer);
    errorTimer = setTimeout(() => { ui.errorBanner.hidden = true; }, 15000);
  }

  ui.errorClose.addEventListener("click", () => { ui.errorBanner.hidden = true; });

  // ---------------------------------------------------------------- the agent's decision

  function showAdvised(m) {
    ui.advised.hidden = false;
    ui.advised.className = "tag";
    if (m.advised) {
      ui.advised.textContent = "advised";
      ui.advised.classList.add("tag-good");
    } else if (m.advice_note) {
      // What became of the advice: nobody answered, below theta_min, or predicted to fail
      // by the affordance model (then the agent did another action, shown beside).
      ui.advised.textContent = m.advice_note.startsWith("your advice")
        ? `${m.advice_note}; the agent did ${m.action}` : `asked · ${m.advice_note}`;
      ui.advised.classList.add("tag-warn");
    } else if (m.asked) {
      ui.advised.textContent = "asked · decided alone";
      ui.advised.classList.add("tag-warn");
    } else {
      ui.advised.textContent = "own choice";
      ui.advised.classList.add("tag-muted");
    }
    const bypasses = Number(m.bypasses) || 0;
    ui.bypasses.hidden = bypasses === 0;
    ui.bypasses.textContent = `${bypasses} bypassed by affordances`;
  }

  function markExecuted(action) {
    for (const button of ui.classes.children) {
      button.classList.toggle("executed", button.dataset.label === action);
      button.classList.remove("sent");
    }
  }

  // ---------------------------------------------------------------- asking

  let askFrame = 0;

  function tickAsk() {
    cancelAnimationFrame(askFrame);
    const asking = session.asking;
    if (!asking) return;
    // Paused, the agent's window stands still (docs/live.md), and so does the countdown.
    const now = performance.now();
    if (session.paused && asking.tick !== undefined) asking.deadline += now - asking.tick;
    asking.tick = now;
    const left = Math.max(0, asking.deadline - now);
    const share = asking.window > 0 ? left / (asking.window * 1000) : 0;
    ui.askBar.style.width = `${(share * 100).toFixed(1)}%`;
    ui.askSeconds.textContent = `${(left / 1000).toFixed(1)} s`;
    if (left <= 0) {
      endAsk("No advice in time: the agent decides alone.");
      return;
    }
    askFrame = requestAnimationFrame(tickAsk);
  }

  function endAsk(text) {
    cancelAnimationFrame(askFrame);
    session.asking = null;
    ui.ask.dataset.asking = "false";
    ui.askText.textContent = text ?? "The agent decides alone.";
    ui.askSeconds.textContent = "";
    ui.askBar.style.width = "0";
  }

  // ---------------------------------------------------------------- advice by keys

  function buildClasses() {
    ui.classes.replaceChildren();
    session.actions.forEach((label, i) => {
      const button = document.createElement("button");
      button.type = "button";
      button.className = "class-btn";
      button.dataset.label = label;
      const key = document.createElement("kbd");
      key.textContent = String(i + 1);
      const name = document.createElement("span");
      name.textContent = label;
      button.append(key, name);
      button.addEventListener("click", () => advise(label));
      ui.classes.append(button);
    });
    // The hints name the environment's last key (the cleaning table's 7).
    for (const el of document.querySelectorAll(".last-key")) el.textContent = String(session.actions.length);
  }

  function advise(label) {
    const t = performance.now();
    if (!sendJson({ type: "advice", label })) return;
    session.pendingKey = { t, label };
    for (const button of ui.classes.children) {
      button.classList.toggle("sent", button.dataset.label === label);
    }
  }

  function typing(target) {
    return target instanceof HTMLElement &&
      (target.tagName === "SELECT" || target.tagName === "TEXTAREA" ||
       (target.tagName === "INPUT" && target.type !== "range"));
  }

  document.addEventListener("keydown", (event) => {
    if (event.ctrlKey || event.metaKey || event.altKey || typing(event.target)) return;
    if (event.code === "Space" || event.key === " ") {
      event.preventDefault();
      if (!event.repeat) pushToTalk(true);
      return;
    }
    if (event.repeat) return;
    const n = Number(event.key);
    if (Number.isInteger(n) && n >= 1 && n <= session.actions.length && !session.done && irlLive.connected) {
      event.preventDefault();
      advise(session.actions[n - 1]);
    }
  });

  document.addEventListener("keyup", (event) => {
    if (event.code === "Space" || event.key === " ") {
      event.preventDefault();
      pushToTalk(false);
    }
  });

  window.addEventListener("blur", () => pushToTalk(false));

  // ---------------------------------------------------------------- pace

  function sliderToPace(v) {
    return PACE_MIN * Math.pow(PACE_MAX / PACE_MIN, v / SLIDER_MAX);
  }

  function paceToSlider(pace) {
    const p = Math.min(PACE_MAX, Math.max(PACE_MIN, pace));
    return Math.round(SLIDER_MAX * Math.log(p / PACE_MIN) / Math.log(PACE_MAX / PACE_MIN));
  }

  function roundPace(p) {
    return p < 10 ? Math.round(p * 10) / 10 : Math.round(p);
  }

  function paceText(p) {
    if (p === 0) return "full pace";
    return `${p < 10 ? p.toFixed(1) : p.toFixed(0)} steps/s`;
  }

  let paceSentAt = 0;
  let paceTimer = null;

  function sendPaceFromSlider() {
    clearTimeout(paceTimer);
    paceTimer = null;
    paceSentAt = performance.now();
    sendJson({ type: "pace", steps_per_second: roundPace(sliderToPace(Number(ui.pace.value))) });
  }

  ui.pace.addEventListener("input", () => {
    const p = roundPace(sliderToPace(Number(ui.pace.value)));
    ui.paceValue.textContent = paceText(p);
    ui.fullPace.setAttribute("aria-pressed", "false");
    const since = performance.now() - paceSentAt;
    if (since > 150) sendPaceFromSlider();
    else if (!paceTimer) paceTimer = setTimeout(sendPaceFromSlider, 150 - since);
  });
  ui.pace.addEventListener("change", sendPaceFromSlider);

  ui.fullPace.addEventListener("click", () => sendJson({ type: "pace", steps_per_second: 0 }));
  ui.play.addEventListener("click", () => sendJson({ type: session.paused ? "play" : "pause" }));
  ui.stepOnce.addEventListener("click", () => sendJson({ type: "step" }));
  ui.finish.addEventListener("click", () => sendJson({ type: "finish_episode" }));

  function showPace(pace, paused) {
    if (typeof pace === "number") {
      session.pace = pace;
      // Not while the person drags the slider: their value is on its way.
      if (document.activeElement !== ui.pace || pace === 0) {
        ui.pace.value = String(pace === 0 ? SLIDER_MAX : paceToSlider(pace));
      }
      ui.paceValue.textContent = paceText(pace);
      ui.fullPace.setAttribute("aria-pressed", String(pace === 0));
    }
    if (typeof paused === "boolean") session.paused = paused;
    ui.play.textContent = session.paused ? "Play" : "Pause";
    ui.stepOnce.disabled = !session.paused || session.done || !irlLive.connected;
  }

  function setControlsEnabled(on) {
    for (const el of [ui.pace, ui.play, ui.finish, ui.fullPace]) el.disabled = !on;
    ui.stepOnce.disabled = !on || !session.paused;
    for (const button of ui.classes.children) button.disabled = !on;
    showMicMode();
  }

  // ---------------------------------------------------------------- predictions and fusion

  function buildPredictionCards() {
    ui.predictions.replaceChildren();
    session.predictionCards.clear();
    for (const modality of session.modalities) addPredictionCard(modality.name, modality.source);
  }

  function addPredictionCard(name, source) {
    const card = document.createElement("div");
    card.className = "pred";
    const head = document.createElement("div");
    head.className = "pred-head";
    const title = document.createElement("span");
    title.className = "pred-name";
    title.textContent = name;
    const label = document.createElement("span");
    label.className = "pred-label muted";
    label.textContent = source === "microphone" ? "say an action" : source === "keys" ? "press a key" : "–";
    const conf = document.createElement("span");
    conf.className = "pred-conf";
    head.append(title, label, conf);
    const bar = document.createElement("div");
    bar.className = "confbar";
    const fill = document.createElement("div");
    fill.className = "confbar-fill";
    bar.append(fill);
    const detail = document.createElement("div");
    detail.className = "pred-detail";
    card.append(head, bar, detail);
    ui.predictions.append(card);
    const entry = { card, label, conf, fill, detail, source };
    session.predictionCards.set(name, entry);
    return entry;
  }

  function showPrediction(m) {
    const name = String(m.modality ?? "?");
    const entry = session.predictionCards.get(name) ?? addPredictionCard(name, "");
    const confidence = Number(m.confidence) || 0;
    entry.label.className = "pred-label";
    entry.label.textContent = m.label ?? "nothing recognised";
    if (m.label === null || m.label === undefined) entry.label.classList.add("muted");
    entry.conf.textContent = confidence.toFixed(2);
    entry.fill.style.width = `${Math.min(100, Math.max(0, confidence * 100)).toFixed(1)}%`;
    entry.detail.replaceChildren(detailNode(m.detail));
    flash(entry.card);
  }

  function showModalityBusy(name, text) {
    const entry = session.predictionCards.get(name);
    if (!entry) return;
    entry.label.className = "pred-label muted";
    entry.label.textContent = text;
    entry.conf.textContent = "";
    entry.fill.style.width = "0";
    entry.detail.replaceChildren();
  }

  function flash(card) {
    card.dataset.fresh = "true";
    clearTimeout(card.freshTimer);
    card.freshTimer = setTimeout(() => { card.dataset.fresh = "false"; }, 1200);
  }

  // The recogniser's detail, whatever its shape: text, a list of hypotheses, or an object.
  function detailNode(detail) {
    if (detail === undefined || detail === null || detail === "") return document.createTextNode("");
    if (typeof detail !== "object") return document.createTextNode(String(detail));
    const list = Array.isArray(detail) ? detail : Array.isArray(detail.hypotheses) ? detail.hypotheses : null;
    if (list) {
      const ol = document.createElement("ol");
      for (const item of list.slice(0, 5)) {
        const li = document.createElement("li");
        li.textContent = hypothesisText(item);
        ol.append(li);
      }
      if (!Array.isArray(detail)) {
        const rest = Object.entries(detail).filter(([k]) => k !== "hypotheses");
        if (rest.length) {
          const wrap = document.createElement("div");
          wrap.append(document.createTextNode(pairsText(rest)), ol);
          return wrap;
        }
      }
      return ol;
    }
    return document.createTextNode(pairsText(Object.entries(detail)));
  }

  function hypothesisText(item) {
    if (item === null || typeof item !== "object") return String(item);
    const text = item.text ?? item.hypothesis ?? item.sentence ?? item.label ?? item.class;
    const score = item.confidence ?? item.score ?? item.probability ?? item.p;
    const parts = [];
    if (text !== undefined) parts.push(`“${text}”`);
    if (item.label !== undefined && text !== item.label) parts.push(`→ ${item.label}`);
    if (typeof score === "number") parts.push(score.toFixed(2));
    return parts.length ? parts.join(" ") : JSON.stringify(item);
  }

  function pairsText(pairs) {
    return pairs
      .map(([k, v]) => `${k}: ${typeof v === "number" ? +v.toFixed(3) : typeof v === "object" ? JSON.stringify(v) : v}`)
      .join(" · ");
  }

  function setTheta() {
    const theta = session.thetaMin ?? 0;
    ui.thetaMark.style.left = `${Math.min(100, Math.max(0, theta * 100)).toFixed(1)}%`;
    ui.thetaMark.title = `theta_min ${theta}`;
  }

  function showFused(m) {
    const confidence = Number(m.confidence) || 0;
    ui.fused.dataset.accepted = String(Boolean(m.accepted));
    ui.fusedLabel.textContent = m.label ?? "no label";
    ui.fusedBar.style.width = `${Math.min(100, Math.max(0, confidence * 100)).toFixed(1)}%`;
    ui.fusedVerdict.hidden = false;
    ui.fusedVerdict.className = `tag ${m.accepted ? "tag-good" : "tag-warn"}`;
    const theta = session.thetaMin === null ? "θmin" : String(session.thetaMin);
    ui.fusedVerdict.textContent = m.accepted
      ? `accepted · ${confidence.toFixed(2)} > ${theta}`
      : `not accepted · ${confidence.toFixed(2)} ≤ ${theta}`;
    ui.fusedVerdict.title = "the fused confidence against theta_min";
    const parts = Array.isArray(m.modalities)
      ? m.modalities.map((x) => `${x.name}: ${x.label ?? "–"} ${(Number(x.confidence) || 0).toFixed(2)}`)
      : [];
    if (m.asked === false) parts.push("unprompted");
    ui.fusedDetail.textContent = parts.join(" · ");
  }

  // ---------------------------------------------------------------- learning curve

  let curveSize = { w: 0, h: 0, dpr: 1 };

  function sizeCurve() {
    const rect = ui.curve.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    if (rect.width !== curveSize.w || rect.height !== curveSize.h || dpr !== curveSize.dpr) {
      curveSize = { w: rect.width, h: rect.height, dpr };
      ui.curve.width = Math.max(1, Math.round(rect.width * dpr));
      ui.curve.height = Math.max(1, Math.round(rect.height * dpr));
    }
  }

  function movingAverage(values, n) {
    const out = [];
    let sum = 0;
    for (let i = 0; i < values.length; i += 1) {
      sum += values[i];
      if (i >= n) sum -= values[i - n];
      out.push(sum / Math.min(i + 1, n));
    }
    return out;
  }

  function niceStep(range, count) {
    const raw = range / count;
    const mag = Math.pow(10, Math.floor(Math.log10(raw)));
    const f = raw / mag;
    return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * mag;
  }

  function drawCurve() {
    sizeCurve();
    const ctx = ui.curve.getContext("2d");
    const { w, h, dpr } = curveSize;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    ctx.font = '11px "DejaVu Sans", sans-serif';
    const values = session.curve.filter((v) => Number.isFinite(v));
    const left = 44, right = 10, top = 22, bottom = 38;
    const pw = w - left - right, ph = h - top - bottom;
    if (pw <= 0 || ph <= 0) return;

    let lo = values.length ? Math.min(...values) : -1;
    let hi = values.length ? Math.max(...values) : 1;
    if (hi - lo < 1e-9) { lo -= 0.5; hi += 0.5; }
    const step = niceStep(hi - lo, 4);
    lo = Math.floor(lo / step) * step;
    hi = Math.ceil(hi / step) * step;
    const n = Math.max(values.length, 2);
    const x = (i) => left + (n === 1 ? 0 : (i / (n - 1)) * pw);
    const y = (v) => top + (1 - (v - lo) / (hi - lo)) * ph;

    ctx.strokeStyle = "#e6e9ed";
    ctx.fillStyle = "#66727f";
    ctx.lineWidth = 1;
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    for (let v = lo; v <= hi + step / 2; v += step) {
      const yy = Math.round(y(v)) + 0.5;
      ctx.beginPath();
      ctx.moveTo(left, yy);
      ctx.lineTo(left + pw, yy);
      ctx.stroke();
      ctx.fillText(+v.toFixed(6) === 0 ? "0" : String(+v.toFixed(2)), left - 6, yy);
    }
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    const xs = niceStep(Math.max(n - 1, 1), 5);
    for (let i = 0; i <= n - 1; i += Math.max(1, xs)) {
      ctx.fillText(String(i + 1), x(i), top + ph + 6);
    }
    ctx.fillText("episode", left + pw / 2, top + ph + 22);

    if (!values.length) {
      ctx.textAlign = "center";
      ctx.textBaseline = "middle";
      ctx.fillText("no episode finished yet", left + pw / 2, top + ph / 2);
      return;
    }

    ctx.fillStyle = "rgba(47, 111, 143, 0.35)";
    values.forEach((v, i) => {
      ctx.beginPath();
      ctx.arc(x(i), y(v), values.length > 200 ? 1.5 : 2.5, 0, Math.PI * 2);
      ctx.fill();
    });

    const avg = movingAverage(values, CURVE_AVERAGE);
    ctx.strokeStyle = "#2f6f8f";
    ctx.lineWidth = 2;
    ctx.lineJoin = "round";
    ctx.beginPath();
    avg.forEach((v, i) => (i ? ctx.lineTo(x(i), y(v)) : ctx.moveTo(x(i), y(v))));
    if (avg.length === 1) ctx.lineTo(x(0) + 1, y(avg[0]));
    ctx.stroke();

    ctx.textBaseline = "middle";
    ctx.textAlign = "right";
    ctx.fillStyle = "#2f6f8f";
    const legend = `— mean of last ${CURVE_AVERAGE}: ${formatNumber(avg[avg.length - 1])}`;
    ctx.fillText(legend, left + pw, 9);
    ctx.fillStyle = "rgba(47, 111, 143, 0.6)";
    ctx.textAlign = "left";
    ctx.fillText(`● return (${values.length} episode${values.length === 1 ? "" : "s"})`, left, 9);
  }

  new ResizeObserver(() => drawCurve()).observe(ui.curve);

  // ---------------------------------------------------------------- utterances

  function addPendingUtterance() {
    const li = document.createElement("li");
    li.className = "utt";
    const id = document.createElement("span");
    id.className = "utt-id";
    id.textContent = "…";
    const heard = document.createElement("span");
    heard.className = "utt-heard muted";
    heard.textContent = "recognising…";
    li.append(id, heard, document.createElement("span"));
    ui.utterances.prepend(li);
    ui.uttEmpty.hidden = true;
    session.pendingUtterances.push(li);
  }

  // One of the session's recordings, utterance or gesture (`kind`), with what was
  // recognised and a choice of what the person meant (a correction of the session's bank).
  // A restored one (from hello) takes no pending item of the list: it was not just sent.
  function addRecording(m, kind, { restored = false } = {}) {
    const n = m[kind];
    const key = `${kind}:${n}`;
    const known = session.recordings.get(key);
    const li = known?.li ?? (kind === "utterance" && !restored ? session.pendingUtterances.shift() : null) ??
      document.createElement("li");
    li.className = "utt";
    li.dataset.kind = kind;
    const id = document.createElement("span");
    id.className = "utt-id";
    const number = typeof n === "number" ? String(n).padStart(4, "0") : String(n);
    id.textContent = kind === "gesture" ? `G${number}` : number;  // G: a gesture
    id.title = `${kind} ${n}`;
    const heard = document.createElement("span");
    heard.className = "utt-heard";
    const label = m.label ?? null;
    heard.textContent = label ?? "not recognised";
    const conf = document.createElement("span");
    conf.className = "muted";
    conf.textContent = ` ${(Number(m.confidence) || 0).toFixed(2)}`;
    heard.append(conf);
    heard.title = typeof m.detail === "string" ? m.detail : "";
    const select = document.createElement("select");
    select.setAttribute("aria-label", `what ${kind} ${n} meant`);
    select.dataset[kind] = String(n);
    if (label === null) {
      const placeholder = new Option("meant…", "", true, true);
      placeholder.disabled = true;
      select.append(placeholder);
    }
    for (const action of session.actions) {
      select.append(new Option(action, action, false, action === label));
    }
    const state = document.createElement("span");
    state.className = "utt-state";
    state.textContent = label === null ? "what did you mean?" : "";
    select.addEventListener("change", () => {
      if (!select.value) return;
      sendJson({ type: "correct", [kind]: n, label: select.value });
      state.textContent = "…";
      select.blur();  // the class keys and space advise again
    });
    li.replaceChildren(id, heard, select, state);
    if (!li.parentNode) ui.utterances.prepend(li);
    ui.uttEmpty.hidden = true;
    session.recordings.set(key, { li, select, label, state });
  }

  // ---------------------------------------------------------------- microphone

  const mic = {
    mode: "off",
    ctx: null,
    stream: null,
    starting: null,
    recording: false,
    chunks: [],        // Float32Array blocks of the utterance being recorded
    recorded: 0,       // samples in chunks
    sentChunks: 0,     // of chunks, how many went to the server as blocks (streaming)
    unsent: 0,         // samples in chunks not sent yet
    preroll: [],       // the last ~300 ms, for voice activity
    prerollSamples: 0,
    pttHeld: false,
    // voice activity
    floor: -70,
    above: 0,
    below: 0,
    speechSamples: 0,
    resampler: null,
  };

  const VAD = {
    onFrames: 3,          // 60 ms above threshold starts an utterance
    hangoverFrames: 35,   // 700 ms below it ends one (live.vad_end, from hello)
    marginDb: 14,         // above the noise floor
    minThresholdDb: -48,
    minSpeechSeconds: 0.25,
    prerollSeconds: 0.3,
  };

  function micSupported() {
    return Boolean(navigator.mediaDevices && navigator.mediaDevices.getUserMedia && window.isSecureContext);
  }

  function setMicStatus(text) {
    ui.micStatus.textContent = text;
  }

  async function startMic() {
    if (mic.ctx) return;
    if (mic.starting) return mic.starting;
    mic.starting = (async () => {
      if (!micSupported()) throw new Error("the microphone needs the page at 127.0.0.1 or localhost");
      setMicStatus("starting the microphone…");
      const stream = await navigator.mediaDevices.getUserMedia({
        audio: { channelCount: 1, echoCancellation: false, noiseSuppression: false, autoGainControl: false },
      });
      let ctx;
      let source;
      try {
        ctx = new AudioContext({ sampleRate: SAMPLE_RATE });
        source = ctx.createMediaStreamSource(stream);
      } catch {
        // A browser that cannot resample a stream into a 16 kHz context: resample here.
        if (ctx) ctx.close();
        ctx = new AudioContext();
        source = ctx.createMediaStreamSource(stream);
      }
      if (ctx.sampleRate !== SAMPLE_RATE) mic.resampler = makeResampler(ctx.sampleRate, SAMPLE_RATE);
      const sink = ctx.createGain();
      sink.gain.value = 0;
      sink.connect(ctx.destination);
      if (ctx.audioWorklet) {
        await ctx.audioWorklet.addModule("mic-worklet.js");
        const node = new AudioWorkletNode(ctx, "irl-mic-capture", { numberOfInputs: 1, numberOfOutputs: 1 });
        node.port.onmessage = (event) => onAudio(event.data);
        source.connect(node);
        node.connect(sink);
      } else {
        const node = ctx.createScriptProcessor(1024, 1, 1);
        node.onaudioprocess = (event) => onAudio(new Float32Array(event.inputBuffer.getChannelData(0)));
        source.connect(node);
        node.connect(sink);
      }
      if (ctx.state === "suspended") await ctx.resume();
      mic.ctx = ctx;
      mic.stream = stream;
      irlLive.mic.ready = true;
      irlLive.mic.error = null;
      showMicMode();
    })();
    try {
      await mic.starting;
    } catch (error) {
      irlLive.mic.error = String(error.message || error);
      setMicStatus(`no microphone: ${irlLive.mic.error}`);
      setMode("off", true);
      throw error;
    } finally {
      mic.starting = null;
    }
  }

  function stopMic() {
    if (mic.recording) endUtterance(false);
    if (mic.stream) for (const track of mic.stream.getTracks()) track.stop();
    if (mic.ctx) mic.ctx.close();
    mic.ctx = null;
    mic.stream = null;
    irlLive.mic.ready = false;
  }

  function makeResampler(from, to) {
    const ratio = from / to;
    let carry = new Float32Array(0);
    let position = 0;
    return (input) => {
      const data = new Float32Array(carry.length + input.length);
      data.set(carry);
      data.set(input, carry.length);
      const out = [];
      const span = Math.max(1, Math.round(ratio));
      while (position + span < data.length) {
        let sum = 0;
        const start = Math.floor(position);
        for (let k = 0; k < span; k += 1) sum += data[start + k];
        out.push(sum / span);
        position += ratio;
      }
      const keep = Math.floor(position);
      carry = data.slice(keep);
      position -= keep;
      return Float32Array.from(out);
    };
  }

  function onAudio(block) {
    const samples = mic.resampler ? mic.resampler(block) : block;
    if (!samples.length) return;
    irlLive.mic.samples += samples.length;
    let energy = 0;
    for (let i = 0; i < samples.length; i += 1) energy += samples[i] * samples[i];
    const db = Math.max(-100, 10 * Math.log10(energy / samples.length + 1e-12));
    irlLive.mic.level = db;
    ui.meterBar.style.width = `${Math.max(0, Math.min(100, ((db + 60) / 60) * 100)).toFixed(0)}%`;

    if (mic.recording) {
      mic.chunks.push(samples);
      mic.recorded += samples.length;
      mic.unsent += samples.length;
      if (session.speechStream && mic.unsent >= STREAM_BLOCK_SAMPLES) sendBlocks();
      if (mic.recorded >= (MAX_UTTERANCE_SECONDS - 0.1) * SAMPLE_RATE) {
        endUtterance(true);
        mic.pttHeld = false;
        ui.talk.classList.remove("recording");
      }
    }
    if (mic.mode === "vad") voiceActivity(samples, db);
    mic.preroll.push(samples);
    mic.prerollSamples += samples.length;
    while (mic.prerollSamples - mic.preroll[0].length >= VAD.prerollSeconds * SAMPLE_RATE) {
      mic.prerollSamples -= mic.preroll.shift().length;
    }
  }

  function voiceActivity(samples, db) {
    const threshold = Math.max(mic.floor + VAD.marginDb, VAD.minThresholdDb);
    if (!mic.recording) {
      // The noise floor follows quiet quickly and loud slowly.
      mic.floor = db < mic.floor ? 0.7 * mic.floor + 0.3 * db : mic.floor + 0.05;
      mic.floor = Math.min(mic.floor, -30);
      mic.above = db > threshold ? mic.above + 1 : 0;
      if (mic.above >= VAD.onFrames) {
        mic.above = 0;
        mic.below = 0;
        mic.speechSamples = 0;
        beginUtterance(true);
        ui.micCard.dataset.speaking = "true";
      }
      return;
    }
    if (db > threshold - 3) {
      mic.below = 0;
      mic.speechSamples += samples.length;
    } else {
      mic.below += 1;
    }
    if (mic.below >= VAD.hangoverFrames) {
      mic.below = 0;
      ui.micCard.dataset.speaking = "false";
      endUtterance(mic.speechSamples >= VAD.minSpeechSeconds * SAMPLE_RATE);
    }
  }

  // The samples as 16-bit PCM, as encodeWav writes them.
  function pcm16(samples, view, offset) {
    for (let i = 0; i < samples.length; i += 1) {
      const s = Math.max(-1, Math.min(1, samples[i]));
      view.setInt16(offset + i * 2, Math.round(s < 0 ? s * 0x8000 : s * 0x7fff), true);
    }
  }

  // Streaming: the utterance's blocks not sent yet, as one binary frame "PCM " + samples.
  function sendBlocks() {
    if (mic.unsent === 0) return;
    const buffer = new ArrayBuffer(4 + mic.unsent * 2);
    const view = new DataView(buffer);
    for (let i = 0; i < 4; i += 1) view.setUint8(i, "PCM ".charCodeAt(i));
    let offset = 4;
    for (; mic.sentChunks < mic.chunks.length; mic.sentChunks += 1) {
      const c = mic.chunks[mic.sentChunks];
      pcm16(c, view, offset);
      offset += c.length * 2;
    }
    mic.unsent = 0;
    send(buffer);
  }

  function beginUtterance(withPreroll, announce = true) {
    mic.recording = true;
    irlLive.mic.recording = true;
    mic.chunks = withPreroll ? mic.preroll.slice() : [];
    mic.recorded = mic.chunks.reduce((n, c) => n + c.length, 0);
    mic.sentChunks = 0;
    mic.unsent = mic.recorded;
    if (announce) sendJson({ type: "speech_begin" });
    if (session.speechStream && mic.unsent > 0) sendBlocks();
    const speech = session.modalities.find((m) => m.source === "microphone");
    if (speech) showModalityBusy(speech.name, "listening…");
    setMicStatus("listening…");
  }

  async function endUtterance(keep) {
    if (!mic.recording) return;
    const t = performance.now();
    mic.recording = false;
    irlLive.mic.recording = false;
    const chunks = mic.chunks;
    const count = mic.recorded;
    mic.chunks = [];
    mic.recorded = 0;
    showMicMode();
    const speech = session.modalities.find((m) => m.source === "microphone");
    if (!keep || count < 0.15 * SAMPLE_RATE) {
      sendJson({ type: "speech_cancel" });
      if (speech) showModalityBusy(speech.name, "abandoned");
      return;
    }
    const samples = new Float32Array(count);
    let offset = 0;
    for (const c of chunks) { samples.set(c, offset); offset += c.length; }
    const wav = encodeWav(samples, SAMPLE_RATE);
    if (session.speechStream) {
      // The rest of the blocks, then the end: the server has decoded the rest already.
      mic.chunks = chunks;
      sendBlocks();
      mic.chunks = [];
      if (!sendJson({ type: "speech_end" })) return;
    } else if (!send(wav)) {
      return;
    }
    session.pendingSpeech = { t, label: null };
    if (speech) showModalityBusy(speech.name, "recognising…");
    addPendingUtterance();
    const sha256 = await sha256Hex(wav);
    irlLive.sentUtterances.push({ bytes: wav.byteLength, sha256, seconds: count / SAMPLE_RATE });
  }

  function encodeWav(samples, rate) {
    const buffer = new ArrayBuffer(44 + samples.length * 2);
    const view = new DataView(buffer);
    const text = (offset, s) => { for (let i = 0; i < s.length; i += 1) view.setUint8(offset + i, s.charCodeAt(i)); };
    text(0, "RIFF");
    view.setUint32(4, 36 + samples.length * 2, true);
    text(8, "WAVE");
    text(12, "fmt ");
    view.setUint32(16, 16, true);        // fmt chunk size
    view.setUint16(20, 1, true);         // PCM
    view.setUint16(22, 1, true);         // mono
    view.setUint32(24, rate, true);
    view.setUint32(28, rate * 2, true);  // bytes per second
    view.setUint16(32, 2, true);         // block align
    view.setUint16(34, 16, true);        // bits per sample
    text(36, "data");
    view.setUint32(40, samples.length * 2, true);
    pcm16(samples, view, 44);
    return buffer;
  }

  async function sha256Hex(buffer) {
    if (!window.crypto || !crypto.subtle) return null;
    const digest = new Uint8Array(await crypto.subtle.digest("SHA-256", buffer));
    return Array.from(digest, (b) => b.toString(16).padStart(2, "0")).join("");
  }

  async function pushToTalk(down) {
    if (down) {
      if (mic.pttHeld || mic.mode === "vad" || session.done || !irlLive.connected) return;
      mic.pttHeld = true;
      ui.talk.classList.add("recording");
      // Told at once: the fusion waits for speech from the moment of the press.
      sendJson({ type: "speech_begin" });
      if (mic.mode === "off") setMode("ptt");
      try {
        await startMic();
      } catch {
        sendJson({ type: "speech_cancel" });
        mic.pttHeld = false;
        ui.talk.classList.remove("recording");
        return;
      }
      if (mic.pttHeld && !mic.recording) beginUtterance(false, false);
      else if (!mic.pttHeld && !mic.recording) sendJson({ type: "speech_cancel" });
    } else {
      if (!mic.pttHeld) return;
      mic.pttHeld = false;
      ui.talk.classList.remove("recording");
      if (mic.recording && mic.mode === "ptt") endUtterance(true);
    }
  }

  ui.talk.addEventListener("pointerdown", (event) => {
    event.preventDefault();
    ui.talk.setPointerCapture(event.pointerId);
    pushToTalk(true);
  });
  for (const type of ["pointerup", "pointercancel", "lostpointercapture"]) {
    ui.talk.addEventListener(type, () => pushToTalk(false));
  }
  ui.talk.addEventListener("keydown", (event) => { if (event.key === "Enter") event.preventDefault(); });

  function setMode(mode, quiet) {
    if (mic.recording) endUtterance(mode === "ptt" && mic.mode === "ptt");
    mic.mode = mode;
    irlLive.mic.mode = mode;
    mic.above = 0;
    mic.below = 0;
    ui.micCard.dataset.speaking = "false";
    for (const seg of ui.segs) seg.setAttribute("aria-pressed", String(seg.dataset.mode === mode));
    if (mode === "off") {
      stopMic();
      if (!quiet) setMicStatus("microphone off");
    } else {
      startMic().catch(() => {});
    }
    showMicMode();
  }

  function showMicMode() {
    ui.talk.disabled = mic.mode === "vad" || session.done || !irlLive.connected;
    if (!mic.ctx) {
      if (mic.mode === "off") ui.meterBar.style.width = "0";
      return;
    }
    if (mic.recording) return;
    setMicStatus(mic.mode === "ptt" ? "hold the button or space to speak" :
                 mic.mode === "vad" ? "speak: your voice is detected" : "microphone off");
  }

  for (const seg of ui.segs) seg.addEventListener("click", () => setMode(seg.dataset.mode));

  // ---------------------------------------------------------------- start

  setInterval(() => {
    const now = performance.now();
    fpsWindow = fpsWindow.filter((t) => now - t <= 2000);
    ui.fps.textContent = fpsWindow.length ? `${(fpsWindow.length / 2).toFixed(0)} per second` : "still";
  }, 1000);

  setControlsEnabled(false);
  drawCurve();
  connect();
})();
