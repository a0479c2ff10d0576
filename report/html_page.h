#pragma once
// One self-contained HTML page: headings, paragraphs, tables and PNG images inlined as base64 data
// URIs, so the page is a single file that can be mailed, attached to a CI run or opened offline.
// The page carries a small script that checks every image decoded and writes the verdict into its
// title and the body's data-image-check attribute ("report ok (N images)", "report: N broken images";
// a script error: "report: script error: ..."), which the browser test reads.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace softbench::report {

class HtmlPage {
 public:
  explicit HtmlPage(std::string title) : title_(std::move(title)) {}

  void AddHeading(const std::string& text);            // a section: <h2>
  void AddParagraph(const std::string& text);          // escaped text
  void AddNote(const std::string& text);               // a paragraph set apart (what is left out and why)
  // Two columns of (name, value) rows.
  void AddTable(const std::vector<std::pair<std::string, std::string>>& rows);
  // Reads `png` and inlines it; throws InputError naming the file when it cannot be read.
  void AddImage(const std::filesystem::path& png, const std::string& caption);

  std::string Render() const;

 private:
  std::string title_;
  std::string body_;
};

// RFC 4648 base64 of `bytes`.
std::string Base64(const std::string& bytes);

}  // namespace softbench::report
