#include "truelight/files/safe_text.hpp"

#include <cstdint>
#include <cstdio>

namespace truelight::files {

namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// The length of the valid UTF-8 sequence at text[i] and its code point; 0 where none starts.
std::size_t sequenceAt(std::string_view text, std::size_t i, char32_t& codePoint) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  std::size_t length = 0;
  char32_t min = 0;
  if (b0 < 0x80) {
    codePoint = b0;
    return 1;
  } else if ((b0 & 0xE0) == 0xC0) {
    length = 2, codePoint = b0 & 0x1F, min = 0x80;
  } else if ((b0 & 0xF0) == 0xE0) {
    length = 3, codePoint = b0 & 0x0F, min = 0x800;
  } else if ((b0 & 0xF8) == 0xF0) {
    length = 4, codePoint = b0 & 0x07, min = 0x10000;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    codePoint = (codePoint << 6) | (byte(i + k) & 0x3F);
  }
  if (codePoint < min || codePoint > 0x10FFFF || (codePoint >= 0xD800 && codePoint <= 0xDFFF)) {
    return 0;
  }
  return length;
}

std::string hexEscape(unsigned char b) {
  char text[5];
  std::snprintf(text, sizeof text, "\\x%02x", b);
  return text;
}

// What decode hands `emit` for a byte that starts no valid sequence (past U+10FFFF: no code point).
constexpr char32_t kNotUtf8 = 0xFFFFFFFF;

// `text` rewritten piece by piece: emit(out, bytes, codePoint) for each valid UTF-8 sequence,
// and emit(out, byte, kNotUtf8) for each byte that starts none.
template <class Emit>
std::string decode(std::string_view text, Emit emit) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    char32_t c = 0;
    const std::size_t n = sequenceAt(text, i, c);
    emit(out, text.substr(i, n == 0 ? 1 : n), n == 0 ? kNotUtf8 : c);
    i += n == 0 ? 1 : n;
  }
  return out;
}

// The XML reference for `c`, or "" where it stands as itself.
std::string_view markupReference(char32_t c) {
  switch (c) {
    case '&':
      return "&amp;";
    case '<':
      return "&lt;";
    case '>':
      return "&gt;";
    case '"':
      return "&quot;";
    case '\'':
      return "&#39;";
    case '\t':
      return "&#9;";
    case '\n':
      return "&#10;";
    case '\r':
      return "&#13;";
    default:
      return {};
  }
}

}  // namespace

std::string validUtf8(std::string_view text) {
  return decode(text, [](std::string& out, std::string_view bytes, char32_t c) {
    out += c == kNotUtf8 ? kReplacement : bytes;
  });
}

std::string escapeMarkup(std::string_view text) {
  return decode(text, [](std::string& out, std::string_view bytes, char32_t c) {
    const std::string_view reference = markupReference(c);
    if (!reference.empty()) {
      out += reference;
    } else if (c == kNotUtf8 || c < 0x20 || c == 0xFFFE || c == 0xFFFF) {
      out += kReplacement;
    } else {
      out += bytes;
    }
  });
}

std::string forTerminal(std::string_view text) {
  return decode(text, [](std::string& out, std::string_view bytes, char32_t c) {
    if (c == kNotUtf8 || c < 0x20 || c == 0x7F || (c >= 0x80 && c < 0xA0)) {
      // A C1 control is two bytes in UTF-8; each is written.
      for (const char b : bytes) out += hexEscape(static_cast<unsigned char>(b));
    } else {
      out += bytes;
    }
  });
}

}  // namespace truelight::files
