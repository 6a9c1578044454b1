#include "quote.hpp"

#include <cstdio>

namespace lightlab {
namespace {

// The length of the UTF-8 sequence starting at text[i], or 0 if it is not valid UTF-8 or is a C1
// control character (U+0080-U+009F, which some terminals obey like ESC).
std::size_t utf8Length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  std::size_t n = 0;
  unsigned min = 0, cp = 0;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2, min = 0x80, cp = c & 0x1Fu;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3, min = 0x800, cp = c & 0x0Fu;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4, min = 0x10000, cp = c & 0x07u;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0u) != 0x80u) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF) || (cp >= 0x80 && cp <= 0x9F)) return 0;
  return n;
}

std::string hexEscape(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02x", c);
  return buf;
}

// Appends text[i...]'s next character to out, escaped; returns how many bytes of text it consumed.
std::size_t appendEscaped(std::string_view text, std::size_t i, bool escapeQuotes, std::string& out) {
  const auto c = static_cast<unsigned char>(text[i]);
  if (c >= 0x80) {
    const std::size_t n = utf8Length(text, i);
    if (n == 0) {
      out += hexEscape(c);
      return 1;
    }
    out.append(text.substr(i, n));
    return n;
  }
  switch (c) {
    case '\n':
      out += "\\n";
      return 1;
    case '\r':
      out += "\\r";
      return 1;
    case '\t':
      out += "\\t";
      return 1;
    case '"':
    case '\\':
      if (escapeQuotes) out += '\\';
      out += char(c);
      return 1;
    default:
      if (c < 0x20 || c == 0x7F)
        out += hexEscape(c);
      else
        out += char(c);
      return 1;
  }
}

// The escaped text of text[begin, end), stopping before the output would pass `limit` bytes.
// Returns the input position reached.
std::size_t escapeInto(std::string_view text, std::size_t begin, std::size_t limit, bool quotes,
                       std::string& out) {
  std::size_t i = begin;
  while (i < text.size()) {
    std::string next;
    const std::size_t used = appendEscaped(text, i, quotes, next);
    if (out.size() + next.size() > limit) break;
    out += next;
    i += used;
  }
  return i;
}

}  // namespace

std::string quote(std::string_view text, std::size_t maxBytes) {
  std::string body;
  const std::size_t reached = escapeInto(text, 0, maxBytes, true, body);
  if (reached == text.size()) return "\"" + body + "\"";
  return "\"" + body + "...\" (" + std::to_string(text.size()) + " bytes)";
}

namespace {

// Line breaks join the lines with " / "; trailing breaks and spaces go.
std::string joinLines(std::string_view text) {
  std::string joined;
  bool pendingBreak = false;
  for (const char c : text) {
    if (c == '\n' || c == '\r') {
      pendingBreak = !joined.empty();
      continue;
    }
    if (pendingBreak) {
      joined += " / ";
      pendingBreak = false;
    }
    joined += c;
  }
  while (!joined.empty() && (joined.back() == ' ' || joined.back() == '\t')) joined.pop_back();
  return joined;
}

// The escaped end of `text` that fits `budget` bytes, starting at a character boundary.
std::string escapedTail(const std::string& text, std::size_t budget) {
  std::size_t start = text.size();
  std::string tail;
  while (start > 0) {
    std::size_t prev = start - 1;
    while (prev > 0 && (static_cast<unsigned char>(text[prev]) & 0xC0u) == 0x80u) --prev;
    std::string candidate;
    if (escapeInto(text, prev, budget, false, candidate) != text.size()) break;
    tail = std::move(candidate);
    start = prev;
  }
  return tail;
}

// oneLine and printable: `prepare` joins lines or keeps them (for escaping).
std::string shortLine(std::string_view text, std::size_t maxBytes, std::string (*prepare)(std::string_view)) {
  // A huge text (a data URI in a library's message) is only looked at near its two ends.
  const std::size_t window = 4 * maxBytes + 16;
  const bool huge = text.size() > 2 * window;
  const std::string head = prepare(huge ? text.substr(0, window) : text);
  std::string out;
  if (!huge && escapeInto(head, 0, maxBytes, false, out) == head.size()) return out;
  // Too long: keep the first part and the last, so a long path still ends with its file name.
  const std::string marker = " ... ";
  const std::size_t tailBudget = maxBytes / 3;
  out.clear();
  escapeInto(head, 0, maxBytes - tailBudget - marker.size(), false, out);
  const std::string tail = huge ? prepare(text.substr(text.size() - window)) : head;
  return out + marker + escapedTail(tail, tailBudget);
}

std::string asIs(std::string_view text) {
  return std::string(text);
}

}  // namespace

std::string oneLine(std::string_view text, std::size_t maxBytes) {
  return shortLine(text, maxBytes, joinLines);
}

std::string printable(std::string_view text, std::size_t maxBytes) {
  return shortLine(text, maxBytes, asIs);
}

}  // namespace lightlab
