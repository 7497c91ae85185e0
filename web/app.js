// The station page: upload → candidates → choice → draw → live progress, driven by /api (see README).
"use strict";

const $ = (id) => document.getElementById(id);
let jobId = null, events = null, pollTimer = null, lastJob = null;

function show(step) {
  for (const s of document.querySelectorAll("[data-step]")) s.hidden = s.id !== step;
}

function showError(message) {
  $("error").textContent = message || "";
  $("error").hidden = !message;
}

function seconds(s) {
  const t = Math.round(s);
  return t >= 60 ? `${Math.floor(t / 60)} min ${t % 60} s` : `${t} s`;
}

async function api(method, path, body) {
  const options = { method };
  if (body instanceof FormData) options.body = body;
  else if (body !== undefined) {
    options.body = JSON.stringify(body);
    options.headers = { "Content-Type": "application/json" };
  }
  const res = await fetch(path, options);
  const data = await res.json().catch(() => ({}));
  if (!res.ok) throw new Error(data.error || `the station answered HTTP ${res.status}`);
  return data;
}

function renderCandidates(job) {
  const grid = $("candidates");
  if (grid.dataset.job !== job.id) {
    grid.dataset.job = job.id;
    grid.replaceChildren();
    for (const c of job.candidates) {
      const card = document.createElement("button");
      card.type = "button";
      card.className = "card";
      card.dataset.index = c.index;
      card.setAttribute("aria-pressed", "false");
      card.setAttribute("data-testid", `candidate-${c.index}`);
      const img = document.createElement("img");
      // Under a drawing-time budget the drawing leaves strokes out: show what will be drawn.
      img.src = job.time_budget_s > 0 ? c.preview : c.sketch;
      img.alt = `Portrait ${c.index}, ${c.style} style`;
      const time = document.createElement("p");
      time.className = "time";
      time.textContent = `about ${seconds(c.seconds)}`;
      const meta = document.createElement("p");
      meta.className = "meta";
      meta.textContent = `${c.style} · ${c.strokes} strokes`;
      card.append(img, time, meta);
      card.addEventListener("click", () => choose(c.index));
      grid.append(card);
    }
  }
  for (const card of grid.children) card.setAttribute("aria-pressed", String(Number(card.dataset.index) === job.choice));
  const chosen = job.candidates.find((c) => c.index === job.choice);
  $("planned").hidden = !chosen;
  if (chosen) {
    if ($("planned-image").getAttribute("src") !== chosen.preview) $("planned-image").src = chosen.preview;
    const within = job.time_budget_s > 0 ? `, within the ${job.time_budget_s} s asked for` : "";
    $("planned-time").textContent = `Planned drawing time: ${seconds(chosen.seconds)}${within} (${chosen.lines} G-code lines).`;
  }
  $("path-note").hidden = job.path !== "universal";
  $("path-note").textContent = "No face was found, so the whole picture was sketched.";
}

function setImage(id, src) {
  const img = $(id);
  img.hidden = !src;
  if (src && img.getAttribute("src") !== src) img.src = src;
}

function render(job) {
  lastJob = job;
  const chosen = job.candidates.find((c) => c.index === job.choice);
  switch (job.state) {
    case "synthesizing":
      show("working");
      break;
    case "ready":
      show("choose");
      renderCandidates(job);
      break;
    case "queued":
    case "drawing": {
      show("drawing");
      const p = job.progress;
      const percent = Math.floor(p.percent);
      $("progress").value = percent;
      $("progress-text").textContent = `${percent}%`;
      let status;
      if (job.state === "queued") status = job.queue_position > 1 ? `Waiting for the arm: ${job.queue_position - 1} drawing(s) before yours.` : "Next on the arm…";
      else if (job.cancel_requested) status = "Cancelling: the pen lifts and the arm goes home.";
      else if (job.terminal && !job.terminal.online) status = "The arm's terminal is offline; the drawing resumes when it is back.";
      else status = `Drawing: about ${seconds(p.eta_s)} left.`;
      $("drawing-status").textContent = status;
      $("cancel-button").disabled = job.cancel_requested;
      setImage("drawing-image", chosen && chosen.preview);
      break;
    }
    default: {
      show("finished");
      const titles = { done: "Done", failed: "Something went wrong", cancelled: "Cancelled" };
      $("finished-title").textContent = titles[job.state] || job.state;
      $("finished-text").textContent = job.state === "done" ? "Your portrait is on the paper." : job.error || "";
      setImage("finished-image", job.state === "done" && chosen ? chosen.preview : null);
      if (job.state === "done") { $("progress").value = 100; $("progress-text").textContent = "100%"; }
      stopWatching();
    }
  }
}

function stopWatching() {
  if (events) events.close();
  events = null;
  clearInterval(pollTimer);
  pollTimer = null;
}

function watch(id) {
  stopWatching();
  jobId = id;
  location.hash = `job=${id}`;
  events = new EventSource(`/api/jobs/${id}/events`);
  events.addEventListener("job", (e) => render(JSON.parse(e.data)));
  events.onerror = () => {
    // The server went away or the stream ended: fall back to polling until it is back.
    if (events) events.close();
    events = null;
    if (!pollTimer && lastJob && !["done", "failed", "cancelled"].includes(lastJob.state)) {
      pollTimer = setInterval(async () => {
        try {
          const job = await api("GET", `/api/jobs/${id}`);
          render(job);
          if (!["done", "failed", "cancelled"].includes(job.state)) { clearInterval(pollTimer); pollTimer = null; watch(id); }
        } catch (err) { /* still away */ }
      }, 2000);
    }
  };
}

async function choose(index) {
  try {
    showError("");
    render(await api("POST", `/api/jobs/${jobId}/choice`, { candidate: index }));
  } catch (err) { showError(err.message); }
}

$("photo").addEventListener("change", () => {
  const f = $("photo").files[0];
  $("photo-label").textContent = f ? f.name : "Take or choose a photo";
});

$("upload-form").addEventListener("submit", async (e) => {
  e.preventDefault();
  const file = $("photo").files[0];
  if (!file) return showError("Choose a photo first.");
  if (file.size > 20 * 1024 * 1024) return showError("The photo is over 20 MB.");
  const form = new FormData();
  form.append("photo", file);
  form.append("time_budget", $("time-budget").value);
  $("upload-button").disabled = true;
  try {
    showError("");
    const job = await api("POST", "/api/jobs", form);
    render(job);
    watch(job.id);
  } catch (err) {
    showError(err.message);
  } finally {
    $("upload-button").disabled = false;
  }
});

$("draw-button").addEventListener("click", async () => {
  try {
    showError("");
    render(await api("POST", `/api/jobs/${jobId}/draw`));
    if (!events) watch(jobId);
  } catch (err) { showError(err.message); }
});

$("cancel-button").addEventListener("click", async () => {
  try { render(await api("POST", `/api/jobs/${jobId}/cancel`)); } catch (err) { showError(err.message); }
});

$("again-button").addEventListener("click", () => {
  stopWatching();
  jobId = null;
  lastJob = null;
  history.replaceState(null, "", location.pathname);
  $("upload-form").reset();
  $("photo-label").textContent = "Take or choose a photo";
  $("candidates").dataset.job = "";
  show("upload");
});

// A reload (or a phone coming back) picks the job up again.
const saved = /job=([0-9a-f]{32})/.exec(location.hash);
if (saved) {
  api("GET", `/api/jobs/${saved[1]}`).then((job) => { render(job); watch(job.id); }).catch(() => show("upload"));
} else {
  show("upload");
}

// The drawing times the station offers, longest first after full detail, its own default selected.
function offerBudgets(choices, standing) {
  const times = choices.filter((c) => typeof c === "number" && c > 0);
  if (standing > 0 && !times.includes(standing)) times.push(standing);
  const select = $("time-budget");
  for (const s of times.sort((a, b) => b - a)) {
    const option = document.createElement("option");
    option.value = String(s);
    option.textContent = `${s} seconds`;
    select.appendChild(option);
  }
  select.value = standing > 0 ? String(standing) : "full";
}

// The operator's retention and drawing times, as the server states them.
fetch("/api/health").then((r) => r.json()).then((h) => {
  if (Array.isArray(h.time_budget_choices)) offerBudgets(h.time_budget_choices, h.time_budget_s || 0);
  if (typeof h.keep_photos_h === "number") {
    document.getElementById("retention-hours").textContent = `after ${h.keep_photos_h >= 1 ? Math.round(h.keep_photos_h) : h.keep_photos_h.toFixed(2)} hours`;
  }
}).catch(() => {});
