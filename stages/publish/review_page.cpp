// OUT/index.html, the page a supervisor reviews the run on. One self-contained file: inline CSS
// and script, relative links only, so it works from file:// with no network. Per scene: the
// video (when one was made) and a frame scrubber over the PNGs (drag, or the arrow keys, Home
// and End when it has focus; stepping wraps, as the turntable loops), the contact sheet, the
// environment's thumbnail and the bake's measured error, every stage with its time or the reason
// it was left out, links to the USD layers, and every file with its size.
#include "stages/publish/run_report.h"

#include <fmt/format.h>

#include <map>

namespace heliograph::publish {
using nlohmann::json;

namespace {

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out.push_back(c);
        }
    }
    return out;
}

std::string bytesText(std::uint64_t b) {
    if (b < 10 * 1024) return fmt::format("{} B", b);
    if (b < 10 * 1024 * 1024) return fmt::format("{:.0f} KB", b / 1024.0);
    return fmt::format("{:.1f} MB", b / (1024.0 * 1024.0));
}

constexpr const char* kStyle =
    "body{font:14px/1.4 system-ui,sans-serif;margin:2em;background:#1d1f21;color:#ddd}"
    "h1{font-size:20px}h2{font-size:17px;margin-top:2.5em;border-top:1px solid #444;padding-top:1em}"
    "h3{font-size:14px;margin:1.2em 0 .3em;color:#aaa}a{color:#81a2be}"
    "img,video{max-width:100%;border:1px solid #444;background:#111}"
    ".media{display:flex;flex-wrap:wrap;gap:1em;align-items:flex-start}"
    ".media figure{margin:0}.media figcaption{color:#999;font-size:12px}"
    ".scrubber{outline:none}.scrubber:focus img{border-color:#f0c674}"
    ".scrubber input{width:100%}.hint{color:#888;font-size:12px}"
    "table{border-collapse:collapse;margin:.3em 0}td,th{padding:2px 10px;border-bottom:1px solid #333;"
    "text-align:left}td.n{text-align:right;font-variant-numeric:tabular-nums}"
    ".ran{color:#f0c674}.cached,.ok{color:#8abeb7}.left-out{color:#888}.failed,.err{color:#cc6666}"
    ".err{white-space:pre-wrap}";

// Steps a scrubber's frames; frames are preloaded so stepping shows each at once.
constexpr const char* kScript = R"(
for (const s of document.querySelectorAll('.scrubber')) {
  const frames = JSON.parse(s.dataset.frames);
  const img = s.querySelector('img'), range = s.querySelector('input'), counter = s.querySelector('.counter');
  for (const f of frames) { const p = new Image(); p.src = f; }
  const show = (i) => {
    i = ((i % frames.length) + frames.length) % frames.length;
    range.value = i; img.src = frames[i]; s.dataset.index = i;
    counter.textContent = (i + 1) + ' / ' + frames.length;
  };
  range.addEventListener('input', () => show(Number(range.value)));
  s.addEventListener('keydown', (e) => {
    const i = Number(range.value);
    const to = {ArrowRight: i + 1, ArrowDown: i + 1, ArrowLeft: i - 1, ArrowUp: i - 1, Home: 0, End: frames.length - 1}[e.key];
    if (to === undefined) return;
    e.preventDefault();
    show(to);
  });
  show(0);
}
)";

std::string stageTable(const std::vector<json>& rows) {
    std::string t = "<table><tr><th>stage</th><th>for</th><th>status</th><th>seconds</th><th>reason</th></tr>\n";
    for (const auto& st : rows) {
        std::string who = st.value("environment", "");
        if (who.empty() && st.contains("scenes")) who = fmt::format("{} scenes", st["scenes"].size());
        if (who.empty()) who = st.value("scene", "");
        const std::string status = st.value("status", "");
        const std::string seconds = status == "left-out" ? "" : fmt::format("{:.3f}", st.value("seconds", 0.0));
        t += fmt::format("<tr><td>{}</td><td>{}</td><td class=\"{}\">{}</td><td class=\"n\">{}</td><td>{}</td></tr>\n",
                         escape(st.value("stage", "")), escape(who), escape(status), escape(status), seconds,
                         escape(st.value("reason", "")));
    }
    return t + "</table>\n";
}

// The bake's own error estimate (environment.json's error_estimate), when the bake made one.
std::string bakeErrors(const json& environment) {
    if (!environment.is_object() || !environment.contains("error_estimate"))
        return "<p class=\"hint\">The bake of this environment carries no error estimate.</p>\n";
    const json& e = environment["error_estimate"];
    std::string t = fmt::format("<p class=\"hint\">Measured against {}.</p>\n", escape(e.value("reference", "")));
    t += "<table><tr><th>product</th><th>mip</th><th>roughness</th><th>mean error</th><th>max error</th>"
         "<th>texels</th></tr>\n";
    for (const auto& p : e.value("products", json::array()))
        t += fmt::format("<tr><td>{}</td><td class=\"n\">{}</td><td class=\"n\">{:.2f}</td><td class=\"n\">{:.3f} %</td>"
                         "<td class=\"n\">{:.3f} %</td><td class=\"n\">{}</td></tr>\n",
                         escape(p.value("product", "")), p.value("mip", 0), p.value("roughness", 0.0),
                         100.0 * p.value("mean_relative", 0.0), 100.0 * p.value("max_relative", 0.0),
                         p.value("texels", 0));
    return t + "</table>\n";
}

std::string media(const std::string& stem, const json& files, const json& settings) {
    std::vector<std::string> frames;
    std::string videoFile;
    for (auto& [name, f] : files.items()) {
        if (name.starts_with("frames/") && name.ends_with(".png")) frames.push_back(urlSegment(stem) + "/" + name);
        if (name.starts_with("turntable.") && !name.ends_with(".usda")) videoFile = name;
    }
    std::sort(frames.begin(), frames.end());
    int w = 512, h = 512;
    std::sscanf(settings.value("size", "512x512").c_str(), "%dx%d", &w, &h);
    const int shownW = std::min(w, 512), shownH = std::max(1, h * shownW / std::max(1, w));
    std::string m = "<div class=\"media\">\n";
    if (!videoFile.empty())
        m += fmt::format("<figure><video src=\"{}/{}\" width=\"{}\" height=\"{}\" controls loop muted autoplay "
                         "playsinline></video><figcaption>{} ({}), loops</figcaption></figure>\n",
                         escape(urlSegment(stem)), escape(videoFile), shownW, shownH, escape(videoFile),
                         bytesText(files[videoFile].value("bytes", std::uint64_t(0))));
    if (!frames.empty()) {
        json list = frames;
        m += fmt::format("<figure class=\"scrubber\" tabindex=\"0\" data-frames=\"{}\"><img src=\"{}\" width=\"{}\" "
                         "height=\"{}\" alt=\"turntable frame\"><input type=\"range\" min=\"0\" max=\"{}\" value=\"0\" "
                         "aria-label=\"frame\"><figcaption><span class=\"counter\">1 / {}</span> &middot; frames: drag, "
                         "or focus and use &larr; &rarr; Home End</figcaption></figure>\n",
                         escape(list.dump()), escape(frames.front()), shownW, shownH, frames.size() - 1, frames.size());
    }
    return m + "</div>\n";
}

std::string sceneSection(const json& sc, const std::vector<json>& rows, const json& disk, const json& settings) {
    const std::string stem = sc.value("stem", "");
    const bool ok = sc.value("status", "") == "ok";
    // Links name the scene's folder percent-encoded (a '%' or '#' in a stem is a character, not a URL's).
    const std::string url = escape(urlSegment(stem));
    std::string h = fmt::format("<section class=\"scene\" id=\"scene-{0}\">\n<h2>{0} <small class=\"{1}\">{2}</small></h2>\n",
                                escape(stem), ok ? "ok" : "failed", escape(sc.value("status", "")));
    h += fmt::format("<p>{} &middot; environment: {}{}</p>\n", escape(sc.value("file", "")),
                     escape(sc.value("environment", "constant ambient")),
                     sc.contains("environment_origin") ? " (" + escape(sc["environment_origin"].get<std::string>()) + ")"
                                                       : "");
    if (sc.contains("error")) h += fmt::format("<p class=\"err\">{}</p>\n", escape(sc["error"].get<std::string>()));
    const json files = disk.value("files", json::object());
    if (ok && !files.empty()) {
        h += media(stem, files, settings);
        if (files.contains("contact_sheet.png"))
            h += fmt::format("<h3>Contact sheet</h3>\n<img src=\"{}/contact_sheet.png\" alt=\"contact sheet\">\n",
                             url);
        h += "<h3>Environment</h3>\n";
        if (files.contains("ibl/environment.png"))
            h += fmt::format("<img src=\"{}/ibl/environment.png\" alt=\"environment\" width=\"256\">\n", url);
        if (files.contains("ibl/environment.json")) h += bakeErrors(disk.value("environment", json()));
        else h += "<p class=\"hint\">Constant ambient: nothing was baked.</p>\n";
        if (files.contains("thumbnails/" + stem + ".png")) {
            h += "<h3>Thumbnail and cards</h3>\n";
            h += fmt::format("<img src=\"{0}/thumbnails/{0}.png\" alt=\"thumbnail\" width=\"128\"> ", url);
            for (const char* face : {"XPos", "XNeg", "YPos", "YNeg", "ZPos", "ZNeg"})
                if (files.contains(fmt::format("cards/{}_{}.png", stem, face)))
                    h += fmt::format("<img src=\"{0}/cards/{0}_{1}.png\" alt=\"card {1}\" title=\"{1}\" width=\"96\"> ",
                                     url, face);
            h += "\n";
        }
    }
    h += "<h3>Stages</h3>\n" + stageTable(rows);
    if (!files.empty()) {
        h += "<h3>USD layers</h3>\n<ul>\n";
        for (auto& [name, f] : files.items())
            if (name.ends_with(".usda") || name.ends_with(".usd") || name.ends_with(".usdc"))
                h += fmt::format("<li><a href=\"{0}/{1}\">{1}</a></li>\n", url, escape(name));
        h += "</ul>\n<h3>Files</h3>\n<table><tr><th>file</th><th>size</th></tr>\n";
        std::uint64_t total = 0, frameBytes = 0;
        int frameCount = 0;
        for (auto& [name, f] : files.items()) {
            const auto b = f.value("bytes", std::uint64_t(0));
            total += b;
            if (name.starts_with("frames/")) {
                frameBytes += b, ++frameCount;
                continue;
            }
            h += fmt::format("<tr><td><a href=\"{0}/{1}\">{1}</a></td><td class=\"n\">{2}</td></tr>\n", url,
                             escape(name), bytesText(b));
        }
        if (frameCount)
            h += fmt::format("<tr><td>frames/ ({} PNGs)</td><td class=\"n\">{}</td></tr>\n", frameCount,
                             bytesText(frameBytes));
        h += fmt::format("<tr><th>total</th><th class=\"n\">{}</th></tr>\n</table>\n", bytesText(total));
    }
    return h + "</section>\n";
}

}  // namespace

std::string indexHtml(const json& report, const json& scenesOnDisk) {
    std::map<std::string, std::vector<json>> byScene;
    std::vector<json> shared;
    for (const auto& st : report.value("stages", json::array())) {
        const std::string s = st.value("scene", "");
        (s.empty() ? shared : byScene[s]).push_back(st);
    }
    const json sum = report.value("summary", json::object());
    const json settings = report.value("settings", json::object());
    std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n";
    // No network: this page loads nothing but its own relative files.
    h += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'self' file:; img-src 'self' file: data:; "
         "media-src 'self' file:; style-src 'unsafe-inline'; script-src 'unsafe-inline'\">\n";
    h += fmt::format("<title>heliograph turntables</title>\n<style>{}</style></head><body>\n", kStyle);
    h += "<h1>heliograph turntables</h1>\n";
    h += fmt::format("<p>{} scenes: {} ok, {} failed. Stages: {} ran, {} cached, {} left out, {} failed. "
                     "Wall time {:.2f} s. {} frames of {} per scene. Cache: {}</p>\n",
                     sum.value("scenes", 0), sum.value("scenes_ok", 0), sum.value("scenes_failed", 0),
                     sum.value("ran", 0), sum.value("cached", 0), sum.value("left_out", 0), sum.value("failed", 0),
                     report.value("wall_seconds", 0.0), settings.value("frames", 0), escape(settings.value("size", "")),
                     escape(report.value("cache", "")));
    for (const auto& sc : report.value("scenes", json::array())) {
        const std::string stem = sc.value("stem", "");
        h += sceneSection(sc, byScene[stem], scenesOnDisk.value(stem, json::object()), settings);
    }
    if (!shared.empty()) h += "<h2>Shared stages</h2>\n" + stageTable(shared);
    if (report.contains("stale") && !report["stale"].empty()) {
        h += "<h2>Stale outputs</h2><ul>\n";
        for (const auto& st : report["stale"])
            h += fmt::format("<li>{} ({}): {}</li>\n", escape(st.value("stem", "")), escape(st.value("status", "")),
                             escape(st.value("reason", "")));
        h += "</ul>\n";
    }
    if (report.contains("not_scenes") && !report["not_scenes"].empty()) {
        h += "<h2>Files that are not scenes</h2><ul>\n";
        for (const auto& n : report["not_scenes"])
            h += fmt::format("<li>{}: {}</li>\n", escape(n.value("file", "")), escape(n.value("reason", "")));
        h += "</ul>\n";
    }
    h += fmt::format("<script>{}</script>\n</body></html>\n", kScript);
    return h;
}

}  // namespace heliograph::publish
