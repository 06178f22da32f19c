// One session of the speechreading experiment (seed section 2) in jsPsych 8, run by JATOS.
// docs/formats.md section 11 describes the files it reads and the records it appends.
//
// Each trial has three steps, as in the lab runner (visemelab run):
//  1. the silent clip (muted), which cannot be skipped: no key is taken while it plays;
//  2. the typed answer, judged here against the study's lexicon (lexicon.json) after the same
//     normalisation as the C++ (normalise.js); a refused entry gets a message, is kept in the
//     record (refused_entries) and the participant types again;
//  3. feedback: the clip again with its sound, the written word on its left.
// The accepted answer is appended to JATOS's result data (jatos.appendResultData, one JSON line)
// before its feedback starts, so a closed tab loses at most the trial in progress. Progress (the
// last answered trial_index of each session) is kept in jatos.studySessionData, which JATOS
// keeps on its server for the study run: a reload resumes at the first unanswered trial.
/* global jatos, initJsPsych, jsPsychVideoKeyboardResponse, jsPsychSurveyHtmlForm, visemelabNormalise */
(function () {
  "use strict";
  const TRIAL_FORMAT = "visemelab.jatos.trial.v1";

  function fail(message) {
    document.body.innerHTML = "";
    const p = document.createElement("p");
    p.className = "visemelab-error";
    p.textContent = message;
    document.body.appendChild(p);
  }

  async function fetchJson(url) {
    const r = await fetch(url);
    if (!r.ok) throw new Error(url + ": HTTP " + r.status);
    return r.json();
  }

  function escapeHtml(s) {
    return s.replace(/[&<>"']/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" })[c]);
  }

  function seconds(ms) {
    return ms === null ? null : Math.round(ms) / 1000;
  }

  // A clip that plays to its end: no key is taken and nothing ends it early (both the silent
  // presentation and the feedback).
  function clipStep(t) {
    return {
      type: jsPsychVideoKeyboardResponse,
      stimulus: [t.clip],
      choices: "NO_KEYS",
      autoplay: true,
      trial_ends_after_video: true,
      response_allowed_while_playing: false,
      width: 640,
    };
  }

  // The plan's fields in jsPsych's own data of every step (jsPsych keeps its own trial_index,
  // so the plan's is plan_trial_index there; the appended record uses the plan's names).
  function planFields(t) {
    return {
      participant: t.participant, group: t.group, session: t.session, plan_trial_index: t.trial_index,
      practice: t.practice, word: t.word, talker: t.talker, stimulus_sha256: t.stimulus_sha256,
    };
  }

  function videoOf() {
    return document.querySelector("#jspsych-video-keyboard-response-stimulus");
  }

  async function start() {
    const session = Number((jatos.componentJsonInput || {}).session);
    const [study, lexicon] = await Promise.all([fetchJson("study.json"), fetchJson("lexicon.json")]);
    const query = jatos.urlQueryParameters || {};
    const sessionData = jatos.studySessionData && typeof jatos.studySessionData === "object" ? jatos.studySessionData : {};
    const participant = query.participant || sessionData.participant;
    if (!participant || !study.participants[participant]) {
      fail("This study link needs ?participant=<your participant id> (got '" + (participant || "") + "').");
      return;
    }
    if (!(session >= 1 && session <= study.sessions)) {
      fail("This component has no valid session number in its JSON input.");
      return;
    }
    const trials = study.participants[participant].sessions[session - 1];
    const progressKey = "answered_session_" + session;
    sessionData.participant = participant;
    // Progress lives in the study run (jatos.studySessionData, on JATOS's server) and, as a
    // mirror, in this browser's localStorage: a participant who comes back through a new study
    // run in the same browser continues too (import-jatos merges every run's results).
    const localKey = "visemelab:" + study.study_uuid + ":" + participant + ":" + progressKey;
    const alreadyAnswered = Math.max(Number(sessionData[progressKey] || 0), Number(localStorage.getItem(localKey) || 0));
    const words = new Set(lexicon.words);

    const jsPsych = initJsPsych({
      on_finish: () => {
        if (session < study.sessions) jatos.startNextComponent();
        else jatos.endStudy();
      },
    });

    const timeline = [];
    for (const t of trials) {
      if (t.trial_index <= alreadyAnswered) continue;
      const state = { presentedAtUtc: "", clipEnd: null, firstKey: null, refused: [], message: "", accepted: false };
      const progress =
        '<div class="visemelab-progress">' + (t.practice ? '<span class="visemelab-practice">practice</span> ' : "") +
        "trial " + t.trial_index + " of " + trials.length + "</div>";

      // 1. The silent clip. choices NO_KEYS and trial_ends_after_video: nothing skips it.
      timeline.push({
        ...clipStep(t),
        data: { visemelab_step: "silent", ...planFields(t) },
        on_start: () => {
          state.presentedAtUtc = new Date().toISOString();
        },
        on_load: () => {
          const v = videoOf();
          v.muted = true;
          v.defaultMuted = true;
        },
        on_finish: () => {
          state.clipEnd = performance.now();
        },
      });

      // 2. The typed answer, judged here; refused entries loop back with a message.
      const ask = {
        type: jsPsychSurveyHtmlForm,
        preamble: () =>
          '<div class="visemelab-question">Which word was it?</div><div class="visemelab-message">' +
          escapeHtml(state.message) + "</div>",
        html:
          '<input type="text" name="response" id="visemelab-response" required autocomplete="off" ' +
          'autocapitalize="off" spellcheck="false" maxlength="40">' + progress,
        autofocus: "visemelab-response",
        button_label: "OK",
        data: { visemelab_step: "answer", ...planFields(t) },
        on_load: () => {
          const field = document.getElementById("visemelab-response");
          field.addEventListener("keydown", (e) => {
            // The response starts with the first key that edits the field (as in the runner).
            if (state.firstKey === null && (e.key.length === 1 || e.key === "Backspace")) state.firstKey = performance.now();
          });
        },
        on_finish: (data) => {
          const now = performance.now();
          const entry = data.response.response;
          const word = visemelabNormalise(entry);
          data.visemelab_entry = entry;
          if (!words.has(word)) {
            state.refused.push(entry);
            state.message = "'" + entry + "' is not a word we know: please type it again.";
            data.visemelab_refused = true;
            return;
          }
          data.visemelab_refused = false;
          state.accepted = true;
          const record = {
            format: TRIAL_FORMAT,
            study_uuid: study.study_uuid,
            participant: t.participant,
            group: t.group,
            session: t.session,
            trial_index: t.trial_index,
            session_trials: trials.length,
            practice: t.practice,
            word: t.word,
            talker: t.talker,
            stimulus_sha256: t.stimulus_sha256,
            parameter_set_sha256: t.parameter_set_sha256,
            response: word,
            refused_entries: state.refused,
            rt_first_key_s: state.firstKey === null ? null : seconds(state.firstKey - state.clipEnd),
            rt_enter_s: seconds(now - state.clipEnd),
            presented_at_utc: state.presentedAtUtc,
            browser_clip_end_ms: Math.round(state.clipEnd),
            browser_accepted_ms: Math.round(now),
            browser_user_agent: navigator.userAgent,
            software_version: study.software_version,
            lexicon_sha256: lexicon.sha256,
          };
          // Appended first, progress second: a reload between them would show the trial again.
          jatos.appendResultData(JSON.stringify(record) + "\n").then(() => {
            sessionData[progressKey] = t.trial_index;
            localStorage.setItem(localKey, String(t.trial_index));
            return jatos.setStudySessionData(sessionData);
          });
        },
      };
      timeline.push({ timeline: [ask], loop_function: () => !state.accepted });

      // 3. Feedback: the clip with its sound, the word on the left.
      timeline.push({
        ...clipStep(t),
        css_classes: ["visemelab-feedback"],
        prompt: '<div class="visemelab-word">' + escapeHtml(t.word) + "</div>",
        data: { visemelab_step: "feedback", ...planFields(t) },
        on_load: () => {
          const v = videoOf();
          v.muted = false;
          if (t.audio) {
            const a = new Audio(t.audio);
            v.addEventListener("play", () => a.play());
          }
        },
      });
    }
    timeline.push({
      type: jsPsychSurveyHtmlForm,
      preamble: '<div class="visemelab-question">Session ' + session + " of " + study.sessions + " is finished. Thank you!</div>",
      html: "",
      button_label: session < study.sessions ? "Continue" : "Finish",
      data: { visemelab_step: "end" },
    });
    jsPsych.run(timeline);
  }

  jatos.onLoad(() => {
    start().catch((e) => fail("The experiment could not start: " + e.message));
  });
})();
