// A stand-in for JATOS's jatos.js, for the browser test only (never packed into a study).
// It offers the calls the experiment uses and sends each to the test server (server.js), which
// records them the way JATOS would: appended result data per component result, the study
// session data kept on the server across reloads.
(function () {
  "use strict";
  const params = new URLSearchParams(window.location.search);
  const component = Number(params.get("component") || "1");
  async function post(path, body) {
    const r = await fetch(path, { method: "POST", headers: { "Content-Type": "text/plain" }, body });
    if (!r.ok) throw new Error(path + ": HTTP " + r.status);
  }
  const jatos = {
    componentJsonInput: null,
    studySessionData: {},
    urlQueryParameters: Object.fromEntries(params.entries()),
    onLoad(callback) {
      fetch("/__jatos/state?component=" + component)
        .then((r) => r.json())
        .then((state) => {
          jatos.componentJsonInput = state.componentJsonInput;
          jatos.studySessionData = state.studySessionData;
          callback();
        });
    },
    appendResultData(text) {
      return post("/__jatos/append?component=" + component, text);
    },
    setStudySessionData(data) {
      return post("/__jatos/session-data", JSON.stringify(data));
    },
    startNextComponent() {
      return post("/__jatos/end?component=" + component, "next");
    },
    endStudy() {
      return post("/__jatos/end?component=" + component, "end");
    },
  };
  window.jatos = jatos;
})();
