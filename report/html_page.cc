#include "report/html_page.h"

#include "common/input_file.h"
#include "common/markup_escape.h"

namespace softbench::report {

std::string Base64(const std::string& bytes) {
  static const char* const kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (two ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += two ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

void HtmlPage::AddHeading(const std::string& text) { body_ += "<h2>" + EscapeMarkup(text) + "</h2>\n"; }

void HtmlPage::AddParagraph(const std::string& text) { body_ += "<p>" + EscapeMarkup(text) + "</p>\n"; }

void HtmlPage::AddNote(const std::string& text) { body_ += "<p class=\"note\">" + EscapeMarkup(text) + "</p>\n"; }

void HtmlPage::AddTable(const std::vector<std::pair<std::string, std::string>>& rows) {
  body_ += "<table>\n";
  for (const auto& [name, value] : rows) {
    body_ += "<tr><th>" + EscapeMarkup(name) + "</th><td>" + EscapeMarkup(value) + "</td></tr>\n";
  }
  body_ += "</table>\n";
}

void HtmlPage::AddImage(const std::filesystem::path& png, const std::string& caption) {
  body_ += "<figure><img alt=\"" + EscapeMarkup(caption) + "\" src=\"data:image/png;base64," + Base64(ReadFile(png)) +
           "\"><figcaption>" + EscapeMarkup(caption) + "</figcaption></figure>\n";
}

std::string HtmlPage::Render() const {
  // The check runs on load: an image that failed to decode has naturalWidth 0.
  // A script error anywhere on the page lands in the DOM too (the first script of the page, so it
  // sees every later one).
  static const char* const kImageCheck = R"(<script>
window.addEventListener('error', function (e) {
  document.documentElement.setAttribute('data-script-error', String(e.message));
  document.title = 'report: script error: ' + e.message;
});
window.addEventListener('load', function () {
  if (document.documentElement.hasAttribute('data-script-error')) return;
  var images = document.images, broken = 0;
  for (var i = 0; i < images.length; ++i) {
    if (!(images[i].complete && images[i].naturalWidth > 0)) ++broken;
  }
  document.title = broken ? 'report: ' + broken + ' broken images' : 'report ok (' + images.length + ' images)';
  document.body.setAttribute('data-image-check', broken ? 'broken' : 'ok');
});
</script>
)";
  static const char* const kStyle = R"(<style>
body { font-family: sans-serif; max-width: 1000px; margin: 1em auto; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; border-bottom: 1px solid #ccc; margin-top: 1.5em; }
figure { margin: 0.5em 0; } img { max-width: 100%; border: 1px solid #eee; }
figcaption { font-size: 0.9em; color: #555; }
table { border-collapse: collapse; font-size: 0.9em; } th, td { padding: 2px 8px; text-align: left; border-bottom: 1px solid #eee; }
th { font-weight: normal; color: #555; } .note { background: #fff6dd; padding: 4px 8px; }
</style>
)";
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + EscapeMarkup(title_) +
         "</title>\n" + kStyle + kImageCheck + "</head>\n<body>\n<h1>" + EscapeMarkup(title_) + "</h1>\n" + body_ +
         "</body>\n</html>\n";
}

}  // namespace softbench::report
