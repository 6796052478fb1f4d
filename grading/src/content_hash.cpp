#include "truelight/grading/content_hash.hpp"

#include <openssl/evp.h>

#include <fstream>
#include <stdexcept>
#include <vector>

namespace truelight::grading {

struct Sha256::Context {
  EVP_MD_CTX* md = nullptr;
  ~Context() { EVP_MD_CTX_free(md); }
};

Sha256::Sha256() : context_(std::make_unique<Context>()) {
  context_->md = EVP_MD_CTX_new();
  if (context_->md == nullptr || EVP_DigestInit_ex(context_->md, EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("OpenSSL: cannot start a SHA-256 digest");
  }
}

Sha256::~Sha256() = default;

void Sha256::update(const void* data, std::size_t size) {
  if (size > 0 && EVP_DigestUpdate(context_->md, data, size) != 1) {
    throw std::runtime_error("OpenSSL: SHA-256 update failed");
  }
}

std::string Sha256::hex() {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(context_->md, digest, &length) != 1) {
    throw std::runtime_error("OpenSSL: SHA-256 final failed");
  }
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < length; ++i) {
    out += kHex[digest[i] >> 4];
    out += kHex[digest[i] & 15];
  }
  return out;
}

std::string sha256Hex(std::string_view bytes) {
  Sha256 h;
  h.update(bytes);
  return h.hex();
}

std::string fileSha256(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  Sha256 h;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    h.update(buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw std::runtime_error(file.string() + ": cannot be read");
  return h.hex();
}

std::string sceneContentHash(const scenes::Scene& scene) {
  Sha256 h;
  h.update(fileSha256(scene.file));
  h.update(scene.variant);
  const auto image = [&](const scenes::Image& i) {
    const int size[2] = {i.width, i.height};
    h.update(size, sizeof size);
    h.update(i.texels.data(), i.texels.size() * sizeof(float));
  };
  for (const scenes::Texture& t : scene.textures) {
    for (const scenes::Image& level : t.levels) image(level);
  }
  for (const scenes::Cubemap& c : scene.cubemaps) {
    for (const scenes::Image& face : c.faces) image(face);
  }
  for (const scenes::Mesh& m : scene.meshes) {
    static_assert(sizeof(scenes::Vertex) == 12 * sizeof(float), "Vertex has padding");
    h.update(m.vertices.data(), m.vertices.size() * sizeof(scenes::Vertex));
    h.update(m.indices.data(), m.indices.size() * sizeof(std::uint32_t));
  }
  return h.hex();
}

}  // namespace truelight::grading
