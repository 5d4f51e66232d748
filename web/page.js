// The robot page's live parts. Its job stream (server-sent events; same origin, so the
// session cookie comes along) says when a job was queued, progressed or ended; the page is
// then fetched again and each section marked data-live swapped in, so every row is rendered
// by the server alone. An experiment's last stage queues no job, so while one is unfinished
// the page is also fetched every few seconds. Without this script the page is the same, only
// not live.
(function () {
  "use strict";
  const jobs = document.querySelector("[data-job-stream]");
  const status = document.getElementById("live-status");
  if (!jobs) return;
  const say = (text) => { if (status) status.textContent = text; };
  let timer = null;
  let refreshing = false;
  const refresh = async () => {
    timer = null;
    if (refreshing) { schedule(); return; }
    refreshing = true;
    try {
      const response = await fetch(location.href, { headers: { Accept: "text/html" } });
      if (!response.ok) throw new Error(`the page answered ${response.status}`);
      const fresh = new DOMParser().parseFromString(await response.text(), "text/html");
      for (const section of document.querySelectorAll("[data-live]")) {
        const replacement = fresh.getElementById(section.id);
        if (replacement) section.replaceWith(document.importNode(replacement, true));
      }
      say(`Live: updated ${new Date().toLocaleTimeString()}.`);
      followExperiments();
    } catch (error) {
      say(`Live updates failed (${error.message}); reload the page.`);
    } finally {
      refreshing = false;
    }
  };
  // Jobs report every iteration; one fetch per burst of events is enough.
  const schedule = () => { if (timer === null) timer = setTimeout(refresh, 400); };
  const followExperiments = () => {
    const unfinished = document.querySelector(
      '#experiments tr[data-status="queued"], #experiments tr[data-status="running"]');
    if (unfinished) setTimeout(schedule, 3000);
  };
  followExperiments();
  const stream = new EventSource(jobs.dataset.jobStream);
  stream.addEventListener("open", () => say("Live: following this robot's jobs."));
  stream.addEventListener("job", schedule);
  stream.addEventListener("error", () => say("Live updates paused; reconnecting…"));
})();
