// What the run report and the campaign report share in writing HTML (docs/report.md §3): text
// escaping, a JSON block safe inside <script>, and the head that forbids every request.
#pragma once

#include <string>
#include <string_view>

namespace iwdsim::report::html {

/// Text for an HTML element or attribute value: < > & " escaped.
inline std::string esc(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

/// `s` with every "</" written "<\/", so that it cannot end the <script> element it is in.
inline std::string script_safe(std::string s) {
  for (std::size_t p = 0; (p = s.find("</", p)) != std::string::npos; p += 3)
    s.replace(p, 2, "<\\/");
  return s;
}

/// "<!doctype html>…<style>": the document's start up to the inlined CSS, with the
/// Content-Security-Policy that lets the page fetch nothing (default-src 'none').
inline std::string head(std::string_view title) {
  return "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
         "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data:\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<title>" +
         esc(title) + "</title>\n<style>";
}

}  // namespace iwdsim::report::html
