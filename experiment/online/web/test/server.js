// Loopback server for the browser test: serves an unpacked study assets folder, the stand-in
// jatos.js in place of JATOS's, and records what the study sends (see jatos-standin.js).
//   const s = await startServer(assetsDir, jasPath); ... s.state; await s.close();
"use strict";
const http = require("http");
const fs = require("fs");
const path = require("path");

const TYPES = { ".html": "text/html", ".js": "text/javascript", ".css": "text/css", ".json": "application/json", ".mp4": "video/mp4", ".wav": "audio/wav" };

function startServer(assetsDir, jasPath) {
  const jas = JSON.parse(fs.readFileSync(jasPath, "utf8"));
  const state = { appended: {}, studySessionData: {}, ended: [], requests: [] };
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, "http://127.0.0.1");
    state.requests.push(url.pathname);
    let body = "";
    req.on("data", (c) => (body += c));
    req.on("end", () => {
      const component = Number(url.searchParams.get("component") || "1");
      if (url.pathname === "/__jatos/state") {
        const c = jas.data.componentList[component - 1];
        res.writeHead(200, { "Content-Type": "application/json" });
        res.end(JSON.stringify({ componentJsonInput: JSON.parse(c.jsonData), studySessionData: state.studySessionData }));
        return;
      }
      if (url.pathname === "/__jatos/append") {
        state.appended[component] = (state.appended[component] || "") + body;
        res.end("ok");
        return;
      }
      if (url.pathname === "/__jatos/session-data") {
        state.studySessionData = JSON.parse(body);
        res.end("ok");
        return;
      }
      if (url.pathname === "/__jatos/end") {
        state.ended.push({ component, how: body });
        res.end("ok");
        return;
      }
      const file = url.pathname === "/jatos.js" ? path.join(__dirname, "jatos-standin.js") : path.join(assetsDir, decodeURIComponent(url.pathname));
      if (!file.startsWith(assetsDir) && file !== path.join(__dirname, "jatos-standin.js")) {
        res.writeHead(403);
        res.end();
        return;
      }
      fs.readFile(file, (err, data) => {
        if (err) {
          res.writeHead(404);
          res.end("not found");
          return;
        }
        res.writeHead(200, { "Content-Type": TYPES[path.extname(file)] || "application/octet-stream" });
        res.end(data);
      });
    });
  });
  return new Promise((resolve) => {
    server.listen(0, "127.0.0.1", () => {
      resolve({ port: server.address().port, state, close: () => new Promise((r) => server.close(r)) });
    });
  });
}

module.exports = { startServer };
