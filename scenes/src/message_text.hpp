// Text from a file, made safe to print in a message: quoted, cut to a readable length, and with
// every byte that is not printable ASCII written as \xNN (a hostile file must not put escape
// sequences on the user's terminal).
#pragma once

#include <string>
#include <string_view>

namespace truelight::scenes::detail {

inline std::string quotedText(std::string_view text, std::size_t limit = 40) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size() && i < limit; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (text.size() > limit) out += "...";
  return out + "\"";
}

}  // namespace truelight::scenes::detail
