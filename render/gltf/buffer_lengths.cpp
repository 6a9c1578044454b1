#include "gltf/buffer_lengths.hpp"

#include <cctype>
#include <filesystem>

#include "error.hpp"
#include "gltf/common.hpp"
#include "quote.hpp"

namespace lightlab::gltf {
namespace {

using nlohmann::json;

// What tinygltf's base64 decoder makes of the text after "base64,": it stops at the first character
// outside the alphabet ('=' included), each 4 characters are 3 bytes, a tail of 2 or 3 is 1 or 2.
std::uint64_t base64DecodedBytes(const std::string& uri, std::size_t start) {
  std::uint64_t n = 0;
  for (std::size_t i = start; i < uri.size(); ++i, ++n) {
    const auto c = static_cast<unsigned char>(uri[i]);
    if (!std::isalnum(c) && c != '+' && c != '/') break;
  }
  return n / 4 * 3 + (n % 4 == 3 ? 2 : n % 4 == 2 ? 1 : 0);
}

// tinygltf's dlib::urldecode: "%XX" is a byte, '+' a space.
std::string percentDecoded(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      out += ' ';
    } else if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
               std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

std::string mismatch(std::size_t b, std::uint64_t declared, const std::string& holder, std::uint64_t held) {
  return "buffer " + std::to_string(b) + " declares byteLength " + std::to_string(declared) + " but " + holder +
         " holds " + std::to_string(held) + (held == 1 ? " byte" : " bytes");
}

}  // namespace

std::optional<std::uint64_t> glbBinChunkBytes(const std::vector<unsigned char>& bytes) {
  if (bytes.size() < 20) return std::nullopt;
  const std::uint64_t pos = 20 + std::uint64_t(readLe32(&bytes[12]));
  if (pos + 8 > bytes.size() || readLe32(&bytes[pos + 4]) != 0x004E4942u) return std::nullopt;
  return readLe32(&bytes[pos]);
}

std::vector<std::string> checkBufferLengths(const std::string& path, const json& root,
                                            const BufferSources& sources) {
  std::vector<std::string> warnings;
  const auto buffers = root.find("buffers");
  if (buffers == root.end() || !buffers->is_array()) return warnings;
  for (std::size_t b = 0; b < buffers->size(); ++b) {
    const json& buffer = (*buffers)[b];
    const auto length = buffer.find("byteLength");
    if (length == buffer.end() || !length->is_number_unsigned()) continue;  // checkRawFields' to report
    const std::uint64_t declared = length->get<std::uint64_t>();
    const auto uri = buffer.find("uri");
    if (uri == buffer.end() || !uri->is_string()) {
      if (!sources.binary || b != 0) continue;  // checkBuffers reports a missing uri
      if (!sources.binChunkBytes)
        throw Error(path, "buffer 0 has no uri and the GLB has no BIN chunk to hold its " +
                              std::to_string(declared) + " bytes");
      const std::uint64_t held = *sources.binChunkBytes;
      if (held < declared) throw Error(path, mismatch(b, declared, "the GLB's BIN chunk", held));
      if (held > declared + 3) {
        warnings.push_back("the GLB's BIN chunk holds " + std::to_string(held) + " bytes, more than buffer 0's " +
                           std::to_string(declared) + " and the 3 bytes of padding the GLB format allows");
      }
      continue;
    }
    const std::string text = uri->get<std::string>();
    if (text.rfind("data:", 0) == 0) {
      const std::size_t comma = text.find(',');
      if (comma == std::string::npos || text.rfind(";base64", comma) != comma - 7) continue;  // tinygltf's
      const std::uint64_t held = base64DecodedBytes(text, comma + 1);
      if (held != declared) throw Error(path, mismatch(b, declared, "its data URI", held));
      continue;
    }
    if (!sources.access) continue;
    const std::string file = allowedUriPath(*sources.access, percentDecoded(text));
    std::error_code ec;
    if (file.empty() || !std::filesystem::is_regular_file(file, ec)) continue;  // the load reports it
    const std::uintmax_t held = std::filesystem::file_size(file, ec);
    if (!ec && held != declared) throw Error(path, mismatch(b, declared, "its file " + quote(text), held));
  }
  return warnings;
}

}  // namespace lightlab::gltf
