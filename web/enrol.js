// irl live, enrolment (docs/live.md, "Enrolment"): the person says (or shows) every
// advice class enrol_takes times (hello; 4, as in the paper), each take asked for by an
// `enrol` message naming its class; the server keeps the recordings as the session's
// train split and answers each with `enrolled`. After the last take `enrol_done` has
// the modality's recogniser learn them (`enrol_trained`). The agent is paused while the
// person enrols.
"use strict";

(() => {
  const $ = (id) => document.getElementById(id);
  const live = window.irlLive;
  if (!live) return;
  const ui = {
    card: $("enrol-card"), status: $("enrol-status"), prompt: $("enrol-prompt"),
    voice: $("enrol-voice"), gestures: $("enrol-gestures"), stop: $("enrol-stop"),
    takes: $("enrol-takes"),
  };
  // What the tests read.
  const state = { source: null, queue: [], index: 0, takes: 4, actions: [], trained: [] };
  live.enrolment = state;
  const send = (message) => live.sendRaw(JSON.stringify(message));

  function idle(text) {
    state.source = null;
    ui.voice.disabled = false;
    ui.gestures.disabled = false;
    ui.stop.hidden = true;
    if (text) ui.prompt.textContent = text;
  }

  function ask() {
    if (state.index >= state.queue.length) {
      send({ type: "enrol_done", source: state.source });
      ui.stop.hidden = true;
      ui.prompt.textContent = "Learning your takes…";
      return;
    }
    const label = state.queue[state.index];
    send({ type: "enrol", source: state.source, label });
    const how = state.source === "microphone" ? "Say" : "Show";
    const take = (state.index % state.takes) + 1;
    ui.prompt.textContent =
      `${how} “${label}”: take ${take} of ${state.takes} (${state.index + 1} of ${state.queue.length})`;
  }

  function start(source) {
    state.source = source;
    state.index = 0;
    state.queue = [];
    for (const action of state.actions) for (let t = 0; t < state.takes; t += 1) state.queue.push(action);
    send({ type: "pause" });
    ui.voice.disabled = true;
    ui.gestures.disabled = true;
    ui.stop.hidden = false;
    ask();
  }

  live.listeners.push((m) => {
    if (m.type === "hello") {
      state.actions = Array.isArray(m.actions) ? m.actions.map(String) : [];
      state.takes = Number.isInteger(m.enrol_takes) && m.enrol_takes > 0 ? m.enrol_takes : 4;
      ui.takes.textContent = String(state.takes);
      const sources = (Array.isArray(m.modalities) ? m.modalities : []).map((x) => x.source);
      ui.voice.hidden = !sources.includes("microphone");
      ui.gestures.hidden = !sources.includes("camera");
      ui.card.hidden = ui.voice.hidden && ui.gestures.hidden;
    } else if (m.type === "enrolled" && state.source) {
      state.index += 1;
      ask();
    } else if (m.type === "enrol_trained") {
      state.trained.push(m);
      ui.status.textContent = `enrolled: ${state.trained.map((t) => t.modality).join(", ")}`;
      idle(`Learned your ${m.takes} takes in ${Number(m.seconds).toFixed(1)} s: ${m.modality} ` +
        "now recognises you. Press play to go on teaching.");
    } else if (m.type === "error" && state.source && /^enrolment of /.test(String(m.message))) {
      idle(String(m.message));
    }
  });
  ui.voice.addEventListener("click", () => start("microphone"));
  ui.gestures.addEventListener("click", () => start("camera"));
  ui.stop.addEventListener("click", () => {
    if (!state.source) return;
    send({ type: "enrol", source: state.source, label: null });
    idle("Enrolment stopped: the takes so far are kept, nothing learned.");
  });
})();
