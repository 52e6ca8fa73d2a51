#include "tasp/common/diagnostics.hpp"

namespace tasp {

std::string Diagnostic::format() const {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (range.begin.line > 0) {
    out += ':' + std::to_string(range.begin.line);
    if (range.begin.col > 0) out += ':' + std::to_string(range.begin.col);
  }
  switch (severity) {
    case Severity::Error: out += ": error: "; break;
    case Severity::Warning: out += ": warning: "; break;
    case Severity::Note: out += ": note: "; break;
  }
  out += message;
  return out;
}

void Diagnostics::report(Severity severity, std::string file, SourceRange range,
                         std::string message) {
  if (severity == Severity::Error) ++errorCount_;
  items_.push_back(Diagnostic{severity, std::move(file), range, std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  for (const auto& d : other.items_) report(d.severity, d.file, d.range, d.message);
}

std::string Diagnostics::formatAll() const {
  std::string out;
  for (const auto& d : items_) {
    out += d.format();
    out += '\n';
  }
  return out;
}

std::string quoted(std::string_view name) {
  constexpr std::size_t kMax = 64;
  std::string out = "`";
  if (name.size() <= kMax) {
    out += name;
  } else {
    out += name.substr(0, kMax);
    out += "...";
  }
  out += '`';
  return out;
}

}  // namespace tasp
