// The scripted participant of the browser test: Debian's chromium (headless, driven by
// puppeteer-core, which never downloads a browser) runs one session of an unpacked study
// archive served on loopback with the stand-in jatos.js, types the given entries, reloads the
// page once in the middle, and writes what the study sent in JATOS's results layout.
//
//   node participant.js --assets DIR --jas FILE --participant P01 --session 1
//        --answers answers.json --reload-after 2 [--new-run-after 4] --results OUT --screenshots DIR --typed typed.json
// answers.json: one array of entries per trial of the session, in order; every entry but the
// last must be refused; "\b" in an entry presses Backspace (a correction).
"use strict";
const fs = require("fs");
const path = require("path");
const puppeteer = require("puppeteer-core");
const { startServer } = require("./server.js");

function args() {
  const out = {};
  const a = process.argv.slice(2);
  for (let i = 0; i < a.length; i += 2) out[a[i].replace(/^--/, "")] = a[i + 1];
  return out;
}

function fail(message) {
  throw new Error(message);
}

async function typeEntry(page, entry) {
  for (const c of entry) {
    if (c === "\b") await page.keyboard.press("Backspace");
    else await page.keyboard.type(c, { delay: 15 });
  }
}

// Waits until the study session data holds the trial_index of the last appended record.
async function progressSaved(server, session) {
  const lines = server.state.appended[session].trim().split("\n");
  const last = JSON.parse(lines[lines.length - 1]).trial_index;
  const deadline = Date.now() + 10000;
  while (server.state.studySessionData["answered_session_" + session] !== last) {
    if (Date.now() > deadline) fail("progress not saved after trial " + last);
    await new Promise((r) => setTimeout(r, 50));
  }
}

async function main() {
  const o = args();
  const assets = path.resolve(o.assets);
  const jas = JSON.parse(fs.readFileSync(o.jas, "utf8"));
  const answers = JSON.parse(fs.readFileSync(o.answers, "utf8"));
  const session = Number(o.session);
  const reloadAfter = Number(o["reload-after"] || "0");
  const newRunAfter = Number(o["new-run-after"] || "0");
  const server = await startServer(assets, o.jas);
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--autoplay-policy=no-user-gesture-required"],
  });
  const errors = [];
  const typed = [];
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 800 });
    page.on("pageerror", (e) => errors.push(String(e)));
    page.on("requestfailed", (r) => errors.push("request failed: " + r.url()));
    const url = "http://127.0.0.1:" + server.port + "/session.html?participant=" + o.participant + "&component=" + session;
    await page.goto(url);
    let answered = 0;
    for (let i = 0; i < answers.length; ++i) {
      const entries = answers[i];
      // Step 1: the silent clip, muted, with no response field while it plays.
      await page.waitForFunction(() => document.querySelector("#jspsych-video-keyboard-response-stimulus") && !document.querySelector(".visemelab-word"), { timeout: 30000 });
      const silent = await page.evaluate(() => {
        const v = document.querySelector("#jspsych-video-keyboard-response-stimulus");
        return { muted: v.muted, field: !!document.getElementById("visemelab-response"), word: !!document.querySelector(".visemelab-word"), t: performance.now() };
      });
      if (!silent.muted || silent.field || silent.word) fail("trial " + (i + 1) + ": the silent step is not a muted clip alone: " + JSON.stringify(silent));
      for (let k = 0; k < entries.length; ++k) {
        await page.waitForSelector("#visemelab-response", { visible: true, timeout: 30000 });
        if (k === 0) {
          const shown = await page.evaluate(() => performance.now());
          if (shown - silent.t < 300) fail("trial " + (i + 1) + ": the response field came " + (shown - silent.t) + " ms after the clip started");
        }
        await typeEntry(page, entries[k]);
        if (i === 0 && k === entries.length - 1 && o.screenshots) await page.screenshot({ path: path.join(o.screenshots, "online-response.png") });
        await page.keyboard.press("Enter");
        if (k < entries.length - 1) {
          const shownText = entries[k].split("").reduce((s, c) => (c === "\b" ? s.slice(0, -1) : s + c), "");
          await page.waitForFunction((t) => {
            const m = document.querySelector(".visemelab-message");
            return m && m.textContent.includes("'" + t + "'");
          }, { timeout: 10000 }, shownText);
        }
      }
      // Step 3: feedback with sound and the written word.
      await page.waitForSelector(".visemelab-word", { timeout: 30000 });
      const feedback = await page.evaluate(() => {
        const v = document.querySelector("#jspsych-video-keyboard-response-stimulus");
        const w = document.querySelector(".visemelab-word");
        return { muted: v.muted, word: w.textContent, word_right: w.getBoundingClientRect().right, video_left: v.getBoundingClientRect().left };
      });
      if (feedback.muted) fail("trial " + (i + 1) + ": the feedback clip is muted");
      if (!(feedback.word_right <= feedback.video_left)) fail("trial " + (i + 1) + ": the written word is not left of the clip: " + JSON.stringify(feedback));
      if (i === 0 && o.screenshots) await page.screenshot({ path: path.join(o.screenshots, "online-feedback.png") });
      const finalText = (e) => e.split("").reduce((s, c) => (c === "\b" ? s.slice(0, -1) : s + c), "");
      typed.push({ index: i, feedback_word: feedback.word, response: finalText(entries[entries.length - 1]), refused: entries.slice(0, -1).map(finalText) });
      answered += 1;
      // The record must be on the server before the next trial (it was sent before feedback).
      const deadline = Date.now() + 10000;
      while ((server.state.appended[session] || "").trim().split("\n").filter(Boolean).length < answered || server.state.studySessionData["answered_session_" + session] === undefined) {
        if (Date.now() > deadline) fail("trial " + (i + 1) + ": nothing appended to the result data");
        await new Promise((r) => setTimeout(r, 50));
      }
      if (answered === reloadAfter) {
        // Close-and-reopen in the middle of the session: wait until progress is saved, reload
        // during the feedback, and expect the next trial, not this one again.
        await progressSaved(server, session);
        await page.reload();
      }
      if (answered === newRunAfter) {
        // A new study run: JATOS's study session data starts empty; the browser's own copy of
        // the progress must carry the session on.
        await progressSaved(server, session);
        server.state.studySessionData = {};
        await page.reload();
      }
    }
    await page.waitForSelector("#jspsych-survey-html-form-next", { visible: true, timeout: 30000 });
    await page.click("#jspsych-survey-html-form-next");
    const deadline = Date.now() + 10000;
    while (server.state.ended.length === 0) {
      if (Date.now() > deadline) fail("the session never ended (no startNextComponent/endStudy)");
      await new Promise((r) => setTimeout(r, 50));
    }
    if (errors.length) fail("errors in the page: " + errors.join("; "));
    if (server.state.requests.some((p) => /^\/(https?:|\/\/)/.test(p))) fail("the page asked for something off the study");
  } finally {
    await browser.close();
    await server.close();
  }
  // JATOS's results layout: metadata.json + study_result_N/comp_result_M/data.txt.
  const compId = session;
  const dir = path.join(o.results, "study_result_1", "comp_result_" + compId);
  fs.mkdirSync(dir, { recursive: true });
  fs.writeFileSync(path.join(dir, "data.txt"), server.state.appended[session] || "");
  const metadata = {
    apiVersion: "1.0.1",
    data: [{
      studyId: 1, studyUuid: jas.data.uuid, studyTitle: jas.data.title,
      studyResults: [{ id: 1, studyState: "FINISHED", workerType: "PersonalMultiple",
        componentResults: [{ id: compId, componentUuid: jas.data.componentList[session - 1].uuid, componentState: "FINISHED", path: "/study_result_1/comp_result_" + compId }] }],
    }],
  };
  fs.writeFileSync(path.join(o.results, "metadata.json"), JSON.stringify(metadata, null, 2));
  fs.writeFileSync(o.typed, JSON.stringify({ study_session_data: server.state.studySessionData, ended: server.state.ended, typed }, null, 2));
}

main().catch((e) => {
  console.error("participant: " + e.message);
  process.exit(1);
});
