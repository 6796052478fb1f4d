// Text that came from input (names, file names) made safe to put where it goes: valid UTF-8 for
// JSON, XML and HTML, and no control characters for a terminal.
#pragma once

#include <string>
#include <string_view>

namespace truelight::files {

// `text` with every byte that does not start a valid UTF-8 sequence (overlong forms, surrogates
// and code points past U+10FFFF included) replaced by U+FFFD.
std::string validUtf8(std::string_view text);

// validUtf8(text) with what XML 1.0 forbids even escaped (C0 controls but tab, line feed and
// carriage return; U+FFFE, U+FFFF) replaced by U+FFFD, and & < > " ' tab, line feed and
// carriage return escaped as references: safe in an XML or HTML text or attribute value.
std::string escapeMarkup(std::string_view text);

// `text` for a terminal: control characters (C0, DEL, C1) written as \xNN, so that a name
// cannot move the cursor, change colours or clear the screen; invalid UTF-8 bytes as \xNN too.
std::string forTerminal(std::string_view text);

}  // namespace truelight::files
