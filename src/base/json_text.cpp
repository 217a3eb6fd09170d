// JSON text with places (see json_text.h).
#include "base/json_text.h"

namespace mocast {

TextPlace placeOfByte(std::string_view text, size_t offset) {
  TextPlace p{1, 1};
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.col = 1;
    } else {
      ++p.col;
    }
  }
  return p;
}

TextPlace placeOfKey(std::string_view text, std::string_view key) {
  const std::string quoted = "\"" + std::string(key) + "\"";
  for (size_t at = text.find(quoted); at != std::string_view::npos;
       at = text.find(quoted, at + 1)) {
    size_t next = at + quoted.size();
    while (next < text.size() &&
           (text[next] == ' ' || text[next] == '\t' || text[next] == '\r' || text[next] == '\n'))
      ++next;
    if (next < text.size() && text[next] == ':') return placeOfByte(text, at);
  }
  return {};
}

Result<nlohmann::json> parseJsonText(const std::string& path, std::string_view text,
                                     const std::string& what, const std::string& hint) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte counts from 1 and names the character the parser stopped at.
    const TextPlace p = placeOfByte(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string why = e.what();
    if (size_t cut = why.find(": syntax error"); cut != std::string::npos)
      why = why.substr(cut + 2);
    return makeError(path, p.line, p.col, what + " is not valid JSON (" + why + ")", hint);
  }
}

}  // namespace mocast
