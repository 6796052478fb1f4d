// Generates the street scene's textures and skyboxes: small, deterministic, no course assets.
// Usage: make_textures OUTPUT_DIR   (writes OUTPUT_DIR/*.png and OUTPUT_DIR/sky/*.png)
// The generated files are committed under scenes/textures/; a test regenerates them and checks
// that every texel matches, so the generator and the files cannot drift apart.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace {

struct Rgba {
  float r, g, b, a;
};

using Pattern = std::function<Rgba(int x, int y, int size)>;

// A reproducible hash of integer coordinates to [0, 1).
float hashNoise(int x, int y, std::uint32_t seed) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 374761393u +
                    static_cast<std::uint32_t>(y) * 668265263u + seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  h ^= h >> 16;
  return static_cast<float>(h & 0xFFFFFFu) / 16777216.0f;
}

// Value noise, tiling with period `period` texels, so repeated textures have no seam.
float tilingNoise(int x, int y, int cell, int period, std::uint32_t seed) {
  const int cells = period / cell;
  const float fx = static_cast<float>(x) / static_cast<float>(cell);
  const float fy = static_cast<float>(y) / static_cast<float>(cell);
  const int x0 = static_cast<int>(std::floor(fx));
  const int y0 = static_cast<int>(std::floor(fy));
  const float tx = fx - static_cast<float>(x0);
  const float ty = fy - static_cast<float>(y0);
  auto at = [&](int cx, int cy) { return hashNoise(cx % cells, cy % cells, seed); };
  const float top = at(x0, y0) * (1 - tx) + at(x0 + 1, y0) * tx;
  const float bottom = at(x0, y0 + 1) * (1 - tx) + at(x0 + 1, y0 + 1) * tx;
  return top * (1 - ty) + bottom * ty;
}

Rgba mixColor(Rgba a, Rgba b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t,
          a.a + (b.a - a.a) * t};
}

bool writePng(const std::filesystem::path& file, int size, const Pattern& pattern) {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(size) * size * 4);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const Rgba c = pattern(x, y, size);
      const float channels[4] = {c.r, c.g, c.b, c.a};
      for (int k = 0; k < 4; ++k) {
        const float v = std::fmin(std::fmax(channels[k], 0.0f), 1.0f);
        pixels[4 * (static_cast<std::size_t>(y) * size + x) + k] =
            static_cast<std::uint8_t>(std::lround(v * 255.0f));
      }
    }
  }
  auto out = OIIO::ImageOutput::create(file.string());
  if (!out) {
    std::fprintf(stderr, "make_textures: %s: %s\n", file.c_str(), OIIO::geterror().c_str());
    return false;
  }
  const OIIO::ImageSpec spec(size, size, 4, OIIO::TypeDesc::UINT8);
  if (!out->open(file.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) ||
      !out->close()) {
    std::fprintf(stderr, "make_textures: %s: %s\n", file.c_str(), out->geterror().c_str());
    return false;
  }
  return true;
}

Rgba grass(int x, int y, int size) {
  const float n = 0.6f * tilingNoise(x, y, 8, size, 1) + 0.4f * tilingNoise(x, y, 2, size, 2);
  return mixColor({0.12f, 0.32f, 0.08f, 1}, {0.35f, 0.62f, 0.18f, 1}, n);
}

// Asphalt along u (the road's length), a dashed white centre line and solid edge lines along v.
Rgba road(int x, int y, int size) {
  const float n = tilingNoise(x, y, 2, size, 3);
  Rgba c = mixColor({0.16f, 0.16f, 0.17f, 1}, {0.30f, 0.30f, 0.31f, 1}, n);
  const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
  const bool edge = v < 0.06f || v > 0.94f;
  const bool dash = std::fabs(v - 0.5f) < 0.025f && x < size / 2;
  if (edge || dash) c = {0.92f, 0.92f, 0.88f, 1};
  return c;
}

// Foliage in the upper part and bark below: trees use nearest filtering, so the texels show.
Rgba tree(int x, int y, int size) {
  const float n = hashNoise(x / 2, y / 2, 4);
  if (y < size * 3 / 4) return mixColor({0.05f, 0.30f, 0.06f, 1}, {0.20f, 0.55f, 0.12f, 1}, n);
  return mixColor({0.28f, 0.17f, 0.08f, 1}, {0.42f, 0.27f, 0.13f, 1}, n);
}

Rgba lampMetal(int x, int y, int size) {
  const float stripe = ((x / (size / 8)) % 2 == 0) ? 0.0f : 1.0f;
  const float n = tilingNoise(x, y, 4, size, 5);
  return mixColor({0.25f, 0.27f, 0.30f, 1}, {0.45f, 0.47f, 0.50f, 1}, 0.7f * stripe + 0.3f * n);
}

// A coarse 8x8 glow pattern, sampled with nearest filtering.
Rgba lampBulb(int x, int y, int size) {
  const int cell = size / 8;
  const float cx = static_cast<float>(x / cell) - 3.5f;
  const float cy = static_cast<float>(y / cell) - 3.5f;
  const float t = std::fmin(std::sqrt(cx * cx + cy * cy) / 5.0f, 1.0f);
  return mixColor({1.0f, 0.97f, 0.80f, 1}, {0.95f, 0.75f, 0.35f, 1}, t);
}

// Glass: a blue tint with alpha 0.5 everywhere, a lighter frame so nearest filtering shows.
Rgba window(int x, int y, int size) {
  const int border = size / 16;
  const bool frame = x < border || y < border || x >= size - border || y >= size - border;
  if (frame) return {0.75f, 0.80f, 0.85f, 0.5f};
  return {0.30f, 0.45f, 0.60f, 0.5f};
}

Rgba carPaint(int x, int y, int size) {
  const float n = tilingNoise(x, y, 16, size, 6);
  return mixColor({0.70f, 0.08f, 0.06f, 1}, {0.85f, 0.15f, 0.10f, 1}, n);
}

Rgba tire(int x, int y, int size) {
  const bool tread = ((x + y / 4) / (size / 16)) % 2 == 0;
  const float n = hashNoise(x, y, 7) * 0.05f;
  const float g = tread ? 0.06f : 0.12f;
  return {g + n, g + n, g + n, 1};
}

Rgba headlight(int, int, int) {
  return {1.0f, 1.0f, 0.92f, 1};
}
Rgba brakelight(int, int, int) {
  return {0.90f, 0.05f, 0.05f, 1};
}

// An 8x8 black-and-white checker: the texture-LOD scene's pattern.
Rgba checker(int x, int y, int size) {
  const int cell = size / 8;
  const float v = ((x / cell + y / cell) % 2 == 0) ? 1.0f : 0.0f;
  return {v, v, v, 1};
}

// Sky faces: a gradient by elevation, from the ground colour below the horizon to the zenith.
// (No stars: at a few texels per face, linear filtering smears a star into a blob.) The same
// direction gives the same colour on every face that meets at an edge (by elevation only).
Pattern skyFace(int face, bool night) {
  return [face, night](int x, int y, int size) -> Rgba {
    // Elevation of the texel's direction: +Y face is the zenith, -Y the nadir.
    const float u = 2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(size) - 1.0f;
    const float v = 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(size) - 1.0f;
    float elevation = 0.0f;  // sin of the elevation angle
    if (face == 2)
      elevation = 1.0f / std::sqrt(1.0f + u * u + v * v);
    else if (face == 3)
      elevation = -1.0f / std::sqrt(1.0f + u * u + v * v);
    else
      elevation = -v / std::sqrt(1.0f + u * u + v * v);
    const Rgba zenith = night ? Rgba{0.01f, 0.01f, 0.04f, 1} : Rgba{0.20f, 0.45f, 0.85f, 1};
    const Rgba horizon = night ? Rgba{0.05f, 0.05f, 0.12f, 1} : Rgba{0.75f, 0.85f, 0.95f, 1};
    const Rgba earth = night ? Rgba{0.02f, 0.02f, 0.02f, 1} : Rgba{0.35f, 0.33f, 0.30f, 1};
    if (elevation < 0.0f) return mixColor(horizon, earth, std::fmin(-elevation * 4.0f, 1.0f));
    return mixColor(horizon, zenith, std::sqrt(elevation));
  };
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_textures OUTPUT_DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(dir / "sky", ec);
  if (ec) {
    std::fprintf(stderr, "make_textures: cannot create %s: %s\n", dir.c_str(),
                 ec.message().c_str());
    return 2;
  }
  struct Entry {
    const char* name;
    int size;
    Pattern pattern;
  };
  const std::vector<Entry> textures = {
      {"grass.png", 64, grass},        {"road.png", 64, road},
      {"tree.png", 32, tree},          {"lamp.png", 32, lampMetal},
      {"lamp_bulb.png", 16, lampBulb}, {"window.png", 32, window},
      {"car_paint.png", 32, carPaint}, {"tire.png", 32, tire},
      {"headlight.png", 4, headlight}, {"brakelight.png", 4, brakelight},
      {"checker.png", 64, checker},
  };
  bool ok = true;
  for (const Entry& t : textures) ok = writePng(dir / t.name, t.size, t.pattern) && ok;
  const char* faceNames[6] = {"px", "nx", "py", "ny", "pz", "nz"};
  for (int night = 0; night < 2; ++night) {
    for (int face = 0; face < 6; ++face) {
      const std::string name = std::string(night ? "night_" : "day_") + faceNames[face] + ".png";
      ok = writePng(dir / "sky" / name, 32, skyFace(face, night != 0)) && ok;
    }
  }
  return ok ? 0 : 1;
}
