// Checks the imported trials CSV against what the scripted participant typed: one row per
// trial of the session, in the plan's order, the plan's fields unchanged, the response the last
// entry (normalised), refused_entries the ones before it, no trial twice.
//   node compare.js PLAN_PARTICIPANT.csv trials.csv typed.json SESSION
"use strict";
const fs = require("fs");
const normalise = require("../normalise.js");
function csv(file) {
  const lines = fs.readFileSync(file, "utf8").trim().split("\n");
  const header = lines[0].split(",");
  return lines.slice(1).map((l) => Object.fromEntries(l.split(",").map((v, i) => [header[i], v])));
}
const [planFile, trialsFile, typedFile, sessionArg, browserFile] = process.argv.slice(2);
const plan = csv(planFile).filter((r) => r.session === sessionArg);
const rows = csv(trialsFile);
const typed = JSON.parse(fs.readFileSync(typedFile, "utf8")).typed;
const problems = [];
if (rows.length !== plan.length) problems.push(rows.length + " rows, the session has " + plan.length);
if (typed.length !== plan.length) problems.push(typed.length + " trials typed, the session has " + plan.length);
for (let i = 0; i < plan.length; ++i) {
  const p = plan[i], r = rows[i] || {}, t = typed[i] || {};
  for (const f of ["participant", "group", "session", "trial_index", "practice", "word", "talker"])
    if (r[f] !== p[f]) problems.push("row " + (i + 1) + ": " + f + " is '" + r[f] + "', the plan says '" + p[f] + "'");
  if (r.response !== normalise(t.response || "")) problems.push("row " + (i + 1) + ": response '" + r.response + "', typed '" + t.response + "'");
  if (r.refused_entries !== (t.refused || []).join("|")) problems.push("row " + (i + 1) + ": refused '" + r.refused_entries + "', typed '" + (t.refused || []).join("|") + "'");
  if (t.feedback_word !== p.word) problems.push("row " + (i + 1) + ": feedback showed '" + t.feedback_word + "', the word is '" + p.word + "'");
  if (!(Number(r.rt_enter_s) > 0) || !(Number(r.rt_first_key_s) > 0) || Number(r.rt_first_key_s) > Number(r.rt_enter_s))
    problems.push("row " + (i + 1) + ": response times " + r.rt_first_key_s + " / " + r.rt_enter_s);
  if (!/^[0-9a-f]{64}$/.test(r.stimulus_sha256)) problems.push("row " + (i + 1) + ": stimulus_sha256 '" + r.stimulus_sha256 + "'");
}
if (browserFile) {
  // The browser's own times: one line per trial, same keys, acceptance after the clip's end.
  const lines = fs.readFileSync(browserFile, "utf8").trim().split("\n").slice(1);
  if (lines.length !== rows.length) problems.push(browserFile + ": " + lines.length + " rows, expected " + rows.length);
  lines.forEach((l, i) => {
    const f = l.split(",");
    const r = rows[i] || {};
    if (f[0] !== r.participant || f[1] !== r.session || f[2] !== r.trial_index) problems.push(browserFile + " row " + (i + 1) + ": keys " + f.slice(0, 3));
    if (!(Number(f[4]) > Number(f[3]))) problems.push(browserFile + " row " + (i + 1) + ": accepted before the clip ended");
  });
}
if (problems.length) {
  console.error("compare: " + problems.length + " problem(s):\n  " + problems.join("\n  "));
  process.exit(1);
}
console.log("compare: " + rows.length + " trials as typed, in the plan's order");
