// SPDX-License-Identifier: BSD-3-Clause
#include "ShadingKernel.h"
#include "CompilerPowf.h"
#include "CoveredColumns.h"
#include "PowerSources.h"
#include "RandomFrame.h"
#include "ReferenceShading.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <thread>
#include <vector>

namespace
{
using namespace tableshade;

// Float arithmetic against double: a stated allowance per unit of light reaching the pixel.
constexpr double FloatAllowance = 2.0e-4;

struct Comparison
{
  double worst = 0.0;       // largest |kernel - reference| seen
  double worstExcess = 0.0; // largest amount by which a pixel passed its tolerance
  long compared = 0;
  long skipped = 0;
};

void Compare(FrameBuffer& frame, const test::RandomFrame& scene, Comparison& result)
{
  ShadingKernel kernel;
  kernel.Prepare(frame, scene.lights, scene.settings, scene.view);
  LinearImage linear(frame.Width(), frame.Height());
  kernel.ShadeRect(frame, { 0, 0, frame.Width(), frame.Height() }, &linear);
  const double tableError = frame.Table().ErrorBound();
  for (int y = 0; y < frame.Height(); ++y)
  {
    for (int x = 0; x < frame.Width(); ++x)
    {
      const test::ReferencePixel reference =
        test::ReferenceShade(frame, scene.lights, scene.settings, scene.view, x, y);
      if (reference.nearDiscontinuity)
      {
        ++result.skipped;
        continue;
      }
      ++result.compared;
      for (int c = 0; c < 3; ++c)
      {
        const double got = linear.At(c, x, y);
        const double difference = std::abs(got - reference.color[c]);
        const double weight = reference.specularWeight[c] + reference.spotWeight[c];
        const double tolerance = tableError * weight + FloatAllowance * (1.0 + weight);
        result.worst = std::max(result.worst, difference);
        result.worstExcess = std::max(result.worstExcess, difference - tolerance);
        ASSERT_LE(difference, tolerance) << "pixel " << x << "," << y << " channel " << c;
      }
    }
  }
}

TEST(ShadingKernel, MatchesDoublePrecisionReferenceOnRandomScenes)
{
  std::mt19937 random(20261213);
  Comparison result;
  for (int scene = 0; scene < 60; ++scene)
  {
    FrameBuffer frame;
    frame.Resize(40, 30);
    const test::RandomFrame randomScene = test::MakeRandomFrame(frame, random, 8);
    Compare(frame, randomScene, result);
    if (HasFatalFailure())
    {
      return;
    }
  }
  std::printf("kernel vs reference: %ld channels-pixels compared, %ld near a discontinuity "
              "skipped, worst difference %.3g (%.3f/255)\n",
    result.compared, result.skipped, result.worst, result.worst * 255.0);
  EXPECT_GT(result.compared, 50000);
  EXPECT_LT(result.skipped, result.compared / 100);
}

// VTK lights a point sprite's every pixel at the sprite's centre (PointSprites): the kernel as
// the reference does, for sprites of seven radii among other surfaces; and the centre matters.
TEST(ShadingKernel, PointSpritesAreLitAtTheirCentresAsTheReferenceIs)
{
  std::mt19937 random(20261222);
  Comparison result;
  long moved = 0;
  long spritePixels = 0;
  for (int scene = 0; scene < 20; ++scene)
  {
    FrameBuffer frame;
    frame.Resize(40, 30);
    const test::RandomFrame randomScene = test::MakeRandomFrame(frame, random, 8);
    ASSERT_LT(frame.Table().RowCount(), static_cast<std::size_t>(packing::MaximumRowsWithSprites));
    PointSprites sprites;
    sprites.radius = { 0.0f, 3.5f, 12.0f, 40.0f, 0.5f, 7.0f, 20.0f, 64.0f };
    std::uniform_int_distribution<int> spriteClass(0, packing::SpriteClasses - 1);
    for (int y = 0; y < frame.Height(); ++y)
    {
      for (int x = 0; x < frame.Width(); ++x)
      {
        GBufferPixel pixel = frame.Pixel(x, y);
        pixel.spriteClass = spriteClass(random);
        spritePixels += pixel.covered && pixel.spriteClass > 0 ? 1 : 0;
        frame.SetPixel(x, y, pixel);
      }
    }
    frame.SetSprites(sprites);
    Compare(frame, randomScene, result);
    if (HasFatalFailure())
    {
      return;
    }
    // The same words with the centres next to the pixels: the image must change.
    FrameBuffer nearby = frame;
    PointSprites close;
    close.radius.fill(1e-4f);
    close.radius[0] = 0.0f;
    nearby.SetSprites(close);
    ShadingKernel kernel;
    kernel.Prepare(frame, randomScene.lights, randomScene.settings, randomScene.view);
    kernel.ShadeRect(frame, { 0, 0, frame.Width(), frame.Height() });
    kernel.ShadeRect(nearby, { 0, 0, frame.Width(), frame.Height() });
    for (std::size_t i = 0; i < frame.PixelCount(); ++i)
    {
      moved += frame.Output()[i] != nearby.Output()[i] ? 1 : 0;
    }
  }
  std::printf("point sprites: %ld sprite pixels, %ld pixels changed by their centres, worst "
              "difference from the reference %.3f/255\n",
    spritePixels, moved, result.worst * 255.0);
  EXPECT_GT(result.compared, 15000);
  EXPECT_GT(moved, spritePixels / 4);
}

TEST(ShadingKernel, ThreadedShadingEqualsSerialBitForBit)
{
  std::mt19937 random(7);
  FrameBuffer serial;
  serial.Resize(97, 83);
  const test::RandomFrame scene = test::MakeRandomFrame(serial, random, 8);
  FrameBuffer threaded = serial;
  ShadingKernel kernel;
  kernel.Prepare(serial, scene.lights, scene.settings, scene.view);
  SerialRunner one;
  kernel.Shade(serial, one);
  ThreadPool pool(4);
  kernel.Prepare(threaded, scene.lights, scene.settings, scene.view);
  kernel.Shade(threaded, pool);
  EXPECT_TRUE(
    std::equal(serial.Output(), serial.Output() + serial.PixelCount(), threaded.Output()));
}

// The read-back's way: the lead copies the inputs in band by band, slowly, into a frame whose
// words are zero (background) until then; the threads that shade bands as they open must see
// every row's words, as if the whole frame had been there from the start.
struct BandCopy
{
  const FrameBuffer* from;
  FrameBuffer* to;
  RowGate* gate;
  PixelRect rect;
  bool opens; // false: the tasks wait for the end of the lead
  // As the pass reads back: the surface and depth words only between the band's covered
  // columns, once its flags are in.
  bool coveredColumnsOnly = false;

  static void Lead(void* context, int)
  {
    auto* c = static_cast<BandCopy*>(context);
    const std::size_t width = static_cast<std::size_t>(c->from->Width());
    const int last = c->rect.y + c->rect.height;
    for (int y = c->rect.y; y < last; y += 5)
    {
      const int end = std::min(y + 5, last);
      const std::size_t first = y * width;
      const std::size_t last = end * width;
      std::copy(c->from->Flags() + first, c->from->Flags() + last, c->to->Flags() + first);
      const PixelRect columns = c->coveredColumnsOnly
        ? CoveredColumns(*c->to, { c->rect.x, y, c->rect.width, end - y })
        : PixelRect{ 0, y, c->from->Width(), end - y };
      for (int row = y; row < end && !columns.Empty(); ++row)
      {
        const std::size_t begin = static_cast<std::size_t>(row) * width + columns.x;
        const std::size_t stop = begin + static_cast<std::size_t>(columns.width);
        std::copy(c->from->Surface() + FrameBuffer::SurfaceWords * begin,
          c->from->Surface() + FrameBuffer::SurfaceWords * stop,
          c->to->Surface() + FrameBuffer::SurfaceWords * begin);
        std::copy(c->from->Depth() + begin, c->from->Depth() + stop, c->to->Depth() + begin);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      if (c->opens)
      {
        c->gate->Open(end);
      }
    }
  }
};

// Shades `rect` of `complete` serially, then of `arriving` while BandCopy brings the words in
// (every word it does not copy holds `stale`), and expects the same image and count.
void ExpectShadingWhileArrivingEqualsSerial(const ShadingKernel& kernel, FrameBuffer& complete,
  FrameBuffer& arriving, const PixelRect& rect, bool opens, bool coveredColumnsOnly,
  std::uint32_t stale)
{
  SerialRunner one;
  ThreadPool pool(4);
  RowGate gate;
  std::fill_n(complete.Output(), complete.PixelCount(), 0u);
  const ShadedPixels counts = kernel.Shade(complete, one, rect);
  EXPECT_GT(counts.covered, 1000u);
  std::fill_n(arriving.Surface(), FrameBuffer::SurfaceWords * arriving.PixelCount(), stale);
  std::fill_n(arriving.Flags(), arriving.PixelCount(), 0u);
  std::fill_n(arriving.Depth(), arriving.PixelCount(), stale);
  std::fill_n(arriving.Output(), arriving.PixelCount(), 0u);
  BandCopy copy{ &complete, &arriving, &gate, rect, opens, coveredColumnsOnly };
  const ShadedPixels arrived =
    kernel.ShadeWhile(arriving, pool, rect, gate, &BandCopy::Lead, &copy);
  EXPECT_EQ(arrived.covered, counts.covered);
  EXPECT_EQ(arrived.lit, counts.lit);
  EXPECT_TRUE(
    std::equal(complete.Output(), complete.Output() + complete.PixelCount(), arriving.Output()))
    << rect.x << "," << rect.y << (opens ? "" : " (a lead that opens nothing)");
}

TEST(ShadingKernel, ShadingWhileRowsArriveEqualsShadingAfterThem)
{
  std::mt19937 random(11);
  FrameBuffer complete;
  complete.Resize(83, 150);
  const test::RandomFrame scene = test::MakeRandomFrame(complete, random, 4);
  ShadingKernel kernel;
  kernel.Prepare(complete, scene.lights, scene.settings, scene.view);
  FrameBuffer arriving = complete; // with the table rows Prepare made
  // Inside the frame; at its right edge, where a row's last vector reads into the next row;
  // and with a lead that opens nothing itself.
  ExpectShadingWhileArrivingEqualsSerial(
    kernel, complete, arriving, { 5, 7, 70, 131 }, true, false, 0u);
  ExpectShadingWhileArrivingEqualsSerial(
    kernel, complete, arriving, { 40, 3, 43, 140 }, true, false, 0u);
  ExpectShadingWhileArrivingEqualsSerial(
    kernel, complete, arriving, { 5, 7, 70, 131 }, false, false, 0u);
}

// The pass reads a band's surface and depth words only between its covered columns
// (CoveredColumns): every other word may be anything, and the image is the same.
TEST(ShadingKernel, OnlyTheCoveredColumnsWordsMatter)
{
  std::mt19937 random(23);
  FrameBuffer complete;
  complete.Resize(83, 150);
  test::RandomFrame scene = test::MakeRandomFrame(complete, random, 4);
  // One blob, as a mesh covers the screen: background outside an ellipse touching the right
  // edge, so that the bands' covered columns are narrower than the rectangle and change.
  for (int y = 0; y < complete.Height(); ++y)
  {
    for (int x = 0; x < complete.Width(); ++x)
    {
      const double u = (x - 60.0) / 23.0;
      const double v = (y - 75.0) / 60.0;
      if (u * u + v * v > 1.0)
      {
        complete.Flags()[static_cast<std::size_t>(y) * complete.Width() + x] = 0u;
      }
    }
  }
  ShadingKernel kernel;
  kernel.Prepare(complete, scene.lights, scene.settings, scene.view);
  FrameBuffer arriving = complete;
  ExpectShadingWhileArrivingEqualsSerial(
    kernel, complete, arriving, { 5, 7, 78, 131 }, true, true, ~0u);
  ExpectShadingWhileArrivingEqualsSerial(
    kernel, complete, arriving, { 36, 0, 47, 150 }, true, true, ~0u);
}

TEST(ShadingKernel, OutputIsTheLinearColorRoundedToEightBits)
{
  std::mt19937 random(9);
  FrameBuffer frame;
  frame.Resize(50, 40);
  const test::RandomFrame scene = test::MakeRandomFrame(frame, random, 4);
  ShadingKernel kernel;
  kernel.Prepare(frame, scene.lights, scene.settings, scene.view);
  LinearImage linear(frame.Width(), frame.Height());
  const ShadedPixels reported =
    kernel.ShadeRect(frame, { 0, 0, frame.Width(), frame.Height() }, &linear);
  int background = 0;
  std::size_t lit = 0;
  for (int y = 0; y < frame.Height(); ++y)
  {
    for (int x = 0; x < frame.Width(); ++x)
    {
      const bool covered = frame.Pixel(x, y).covered;
      background += covered ? 0 : 1;
      lit += covered && frame.Pixel(x, y).lit ? 1 : 0;
      const std::uint32_t rgba = frame.Output()[static_cast<std::size_t>(y) * frame.Width() + x];
      ASSERT_EQ(rgba >> 24, covered ? 255u : 0u) << x << "," << y;
      for (int c = 0; c < 3; ++c)
      {
        const auto expected = static_cast<std::uint32_t>(linear.At(c, x, y) * 255.0f + 0.5f);
        ASSERT_EQ((rgba >> (8 * c)) & 0xFFu, covered ? expected : 0u) << x << "," << y;
      }
    }
  }
  EXPECT_GT(background, 0);
  EXPECT_EQ(reported.covered, frame.PixelCount() - static_cast<std::size_t>(background));
  // The random frame holds unlit surfaces too: lit counts only the others.
  EXPECT_GT(lit, 0u);
  EXPECT_LT(lit, reported.covered);
  EXPECT_EQ(reported.lit, lit);
}

TEST(ShadingKernel, OneMaterialAmongOtherRowsItDoesNotNeedMatchesTheReference)
{
  // The kernel looks a vector's row up once when every lane that needs one has the same row.
  // Here the shaded pixels all have one exponent, among background pixels that still hold an
  // earlier frame's words of another row and unlit pixels packed with a third: a wrong choice
  // of row would show in the shaded pixels' specular.
  std::mt19937 random(11);
  FrameBuffer frame;
  frame.Resize(67, 9);
  test::RandomFrame scene = test::MakeRandomFrame(frame, random, 8);
  const SpecularRow shadedRow = frame.Table().RowFor(40.0f);
  const SpecularRow staleRow = frame.Table().RowFor(2.0f);
  const SpecularRow unlitRow = frame.Table().RowFor(110.0f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<GBufferPixel> pixels;
  for (int y = 0; y < frame.Height(); ++y)
  {
    for (int x = 0; x < frame.Width(); ++x)
    {
      GBufferPixel pixel = frame.Pixel(x, y);
      pixel.covered = true;
      pixel.lit = true;
      pixel.row = staleRow;
      frame.SetPixel(x, y, pixel);
      const float kind = unit(random);
      pixel.covered = kind >= 0.15f;
      pixel.lit = kind >= 0.25f;
      pixel.row = pixel.lit ? shadedRow : unlitRow;
      pixels.push_back(pixel);
    }
  }
  ASSERT_TRUE(frame.NextFrameTag());
  int shaded = 0;
  for (int y = 0; y < frame.Height(); ++y)
  {
    for (int x = 0; x < frame.Width(); ++x)
    {
      const GBufferPixel& pixel = pixels[static_cast<std::size_t>(y) * frame.Width() + x];
      if (pixel.covered)
      {
        frame.SetPixel(x, y, pixel);
        shaded += pixel.lit ? 1 : 0;
      }
    }
  }
  Comparison result;
  Compare(frame, scene, result);
  EXPECT_GT(shaded, frame.Width() * frame.Height() / 2);
  EXPECT_GT(result.compared, static_cast<long>(frame.PixelCount() * 9 / 10));
}

TEST(ShadingKernel, PreparingAgainBuildsNoRow)
{
  std::mt19937 random(3);
  FrameBuffer frame;
  frame.Resize(16, 16);
  const test::RandomFrame scene = test::MakeRandomFrame(frame, random, 8);
  ShadingKernel kernel;
  kernel.Prepare(frame, scene.lights, scene.settings, scene.view);
  const std::size_t rows = frame.Table().RowCount();
  for (int i = 0; i < 5; ++i)
  {
    kernel.Prepare(frame, scene.lights, scene.settings, scene.view);
  }
  EXPECT_EQ(frame.Table().RowCount(), rows);
}

// The pass reads the depth words back only when ReadsDepth() says the shading uses them.
TEST(ShadingKernel, DepthWordsMatterExactlyWhenItSaysItReadsThem)
{
  std::mt19937 random(13);
  FrameBuffer frame;
  frame.Resize(97, 61);
  test::RandomFrame scene = test::MakeRandomFrame(frame, random, 4);
  // A perspective camera.
  scene.view.projection = glm::perspective(glm::radians(40.0f), 97.0f / 61.0f, 0.5f, 40.0f);
  const auto changedPixels = [&frame](const ShadingKernel& kernel)
  {
    std::fill_n(frame.Output(), frame.PixelCount(), 0u);
    kernel.ShadeRect(frame, { 0, 0, frame.Width(), frame.Height() });
    const std::vector<std::uint32_t> before(frame.Output(), frame.Output() + frame.PixelCount());
    std::vector<std::uint32_t> depth(frame.Depth(), frame.Depth() + frame.PixelCount());
    for (std::size_t i = 0; i < frame.PixelCount(); ++i)
    {
      frame.Depth()[i] = depth[i] ^ 0x40000000u; // another depth, never the same
    }
    kernel.ShadeRect(frame, { 0, 0, frame.Width(), frame.Height() });
    std::copy(depth.begin(), depth.end(), frame.Depth());
    long changed = 0;
    for (std::size_t i = 0; i < frame.PixelCount(); ++i)
    {
      changed += frame.Output()[i] != before[i] ? 1 : 0;
    }
    return changed;
  };
  // Directional lights: nothing depends on the depth, with a viewer at infinity or a local one
  // (whose direction is that of the pixel's ray).
  std::vector<Light> directional;
  for (Light light : scene.lights)
  {
    light.positional = false;
    directional.push_back(light);
  }
  ShadingKernel kernel;
  for (const bool local : { false, true })
  {
    scene.settings.localViewer = local;
    kernel.Prepare(frame, directional, scene.settings, scene.view);
    EXPECT_FALSE(kernel.ReadsDepth()) << local;
    EXPECT_EQ(changedPixels(kernel), 0) << local;
  }
  // ... and the local viewer's direction from the ray is the one the depth gives.
  test::RandomFrame directionalScene = scene;
  directionalScene.lights = directional;
  Comparison local;
  Compare(frame, directionalScene, local);
  EXPECT_GT(local.compared, static_cast<long>(frame.PixelCount() / 2));
  // One positional light needs every lit pixel's position.
  std::vector<Light> positional = directional;
  positional.back().positional = true;
  positional.back().position = { 0.0f, 0.0f, 1.0f };
  positional.back().coneAngle = 180.0f;
  kernel.Prepare(frame, positional, scene.settings, scene.view);
  EXPECT_TRUE(kernel.ReadsDepth());
  EXPECT_GT(changedPixels(kernel), static_cast<long>(frame.PixelCount() / 4));
}

// A sheared projection, as VTK's stereo makes (x += s (z + D) about the focal distance D), puts
// the projection's centre off the eye: a local viewer then needs each surface's own point.
TEST(ShadingKernel, ALocalViewerOffTheProjectionCentreReadsTheDepth)
{
  std::mt19937 random(17);
  FrameBuffer frame;
  frame.Resize(73, 59);
  test::RandomFrame scene = test::MakeRandomFrame(frame, random, 3);
  for (Light& light : scene.lights)
  {
    light.positional = false;
  }
  scene.settings.localViewer = true;
  glm::mat4 shear(1.0f);
  shear[2][0] = 0.05f;
  shear[3][0] = 0.05f * 10.0f;
  scene.view.projection = glm::perspective(glm::radians(40.0f), 73.0f / 59.0f, 0.5f, 40.0f) * shear;
  ShadingKernel kernel;
  kernel.Prepare(frame, scene.lights, scene.settings, scene.view);
  EXPECT_TRUE(kernel.ReadsDepth());
  Comparison result;
  Compare(frame, scene, result);
  EXPECT_GT(result.compared, static_cast<long>(frame.PixelCount() / 2));
}

// The pass decides before its draw whether to draw the depth words, from which lights are
// positional, before their positions are final: Prepare() must never read them when that said
// no, and reads them exactly when it says so for the lights it keeps.
TEST(ShadingKernel, ReadsDepthIsKnownBeforeTheLightsPositions)
{
  std::mt19937 random(19);
  FrameBuffer frame;
  frame.Resize(8, 8);
  test::RandomFrame scene = test::MakeRandomFrame(frame, random, 2);
  glm::mat4 shear(1.0f);
  shear[2][0] = 0.05f;
  shear[3][0] = 0.05f * 10.0f;
  const glm::mat4 perspective = glm::perspective(glm::radians(40.0f), 1.0f, 0.5f, 40.0f);
  Light kept = scene.lights.front();
  kept.positional = true;
  kept.position = { 0.0f, 1.0f, 2.0f };
  Light dropped = kept;
  dropped.position.x = std::numeric_limits<float>::quiet_NaN();
  std::vector<Light> directional = scene.lights;
  for (Light& light : directional)
  {
    light.positional = false;
  }
  int readsDepth = 0;
  ShadingKernel kernel;
  // A local viewer in parallel projection looks from the view-space origin as VTK's shaders do:
  // normalize(-position), which differs along a pixel's ray, so it reads the depth too.
  const glm::mat4 parallel = glm::ortho(-4.0f, 4.0f, -3.0f, 3.0f, 0.5f, 40.0f);
  for (const glm::mat4& projection : { perspective, perspective * shear, parallel })
  {
    for (const bool local : { false, true })
    {
      scene.settings.localViewer = local;
      scene.view.projection = projection;
      const bool withoutPositional = ShadingKernel::ReadsDepth(false, scene.settings, scene.view);
      EXPECT_TRUE(ShadingKernel::ReadsDepth(true, scene.settings, scene.view));
      kernel.Prepare(frame, directional, scene.settings, scene.view);
      EXPECT_EQ(kernel.ReadsDepth(), withoutPositional) << local;
      std::vector<Light> lights = directional;
      lights.push_back(dropped);
      kernel.Prepare(frame, lights, scene.settings, scene.view);
      EXPECT_EQ(kernel.ReadsDepth(), withoutPositional) << local;
      lights.push_back(kept);
      kernel.Prepare(frame, lights, scene.settings, scene.view);
      EXPECT_TRUE(kernel.ReadsDepth()) << local;
      readsDepth += withoutPositional ? 1 : 0;
    }
  }
  // For directional lights only a local viewer off the projection's centre reads the depth:
  // the sheared perspective's, and the parallel projection's, whose eye is at infinity.
  EXPECT_EQ(readsDepth, 2);
}

} // namespace

namespace
{
using namespace tableshade;

TEST(ShadingKernel, RectanglesEqualTheWholeFrameBitForBit)
{
  // Odd sizes: spans end mid-vector; pixels outside a rectangle, and uncovered ones, are left
  // as they were.
  for (const int width : { 1, 3, 17, 61 })
  {
    std::mt19937 random(width);
    FrameBuffer whole;
    whole.Resize(width, 13);
    const test::RandomFrame scene = test::MakeRandomFrame(whole, random, 4);
    FrameBuffer byRow = whole;
    ShadingKernel kernel;
    kernel.Prepare(whole, scene.lights, scene.settings, scene.view);
    kernel.ShadeRect(whole, { 0, 0, whole.Width(), whole.Height() });
    kernel.Prepare(byRow, scene.lights, scene.settings, scene.view);
    std::fill(byRow.Output(), byRow.Output() + byRow.PixelCount(), 0x12345678u);
    // Columns split at an odd place, one row at a time.
    const int split = width / 3;
    for (int row = 0; row < byRow.Height(); ++row)
    {
      kernel.ShadeRect(byRow, { split, row, width - split, 1 });
    }
    for (int y = 0; y < whole.Height(); ++y)
    {
      for (int x = 0; x < width; ++x)
      {
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        const bool written = x >= split && whole.Pixel(x, y).covered;
        ASSERT_EQ(byRow.Output()[i], written ? whole.Output()[i] : 0x12345678u)
          << "width " << width << " pixel " << x << "," << y;
      }
    }
  }
}

TEST(ShadingKernel, UncoveredPixelsTakeTheBackgroundWordOnlyWhileOneIsSet)
{
  // Odd widths and an odd column split, as above: partial vectors at both ends of a span.
  constexpr std::uint32_t Before = 0x12345678u;
  constexpr std::uint32_t Background = 0x80402010u;
  for (const int width : { 1, 3, 17, 61 })
  {
    std::mt19937 random(100 + width);
    FrameBuffer reference;
    reference.Resize(width, 13);
    const test::RandomFrame scene = test::MakeRandomFrame(reference, random, 2);
    // A whole row uncovered: vectors with no covered lane at all, at every width.
    for (int x = 0; x < width; ++x)
    {
      reference.SetPixel(x, 4, GBufferPixel{});
    }
    FrameBuffer filled = reference;
    ShadingKernel kernel;
    kernel.Prepare(reference, scene.lights, scene.settings, scene.view);
    kernel.ShadeRect(reference, { 0, 0, width, reference.Height() });
    const int split = width / 3;
    const PixelRect rect{ split, 2, width - split, 9 };
    FrameBuffer kept = filled;
    std::fill(filled.Output(), filled.Output() + filled.PixelCount(), Before);
    std::fill(kept.Output(), kept.Output() + kept.PixelCount(), Before);
    kernel.SetBackground(Background);
    kernel.Prepare(filled, scene.lights, scene.settings, scene.view);
    kernel.ShadeRect(filled, rect);
    kernel.SetBackground(std::nullopt);
    kernel.Prepare(kept, scene.lights, scene.settings, scene.view);
    kernel.ShadeRect(kept, rect);
    std::size_t backgroundPixels = 0;
    for (int y = 0; y < reference.Height(); ++y)
    {
      for (int x = 0; x < width; ++x)
      {
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        const bool inside = x >= split && y >= rect.y && y < rect.y + rect.height;
        const bool covered = reference.Pixel(x, y).covered;
        backgroundPixels += inside && !covered ? 1 : 0;
        const std::uint32_t shaded = reference.Output()[i];
        ASSERT_EQ(filled.Output()[i],
          !inside     ? Before
            : covered ? shaded
                      : Background)
          << "width " << width << " pixel " << x << "," << y;
        ASSERT_EQ(kept.Output()[i], inside && covered ? shaded : Before)
          << "width " << width << " pixel " << x << "," << y;
      }
    }
    EXPECT_GE(backgroundPixels, static_cast<std::size_t>(width - split)) << "width " << width;
  }
}

// The benchmarks' compiler-vectorised powf at each width it is called with, on the widths this
// CPU can run.
TEST(ShadingKernel, CompilerPowfAgreesWithStdPowAtEveryWidth)
{
  std::vector<std::size_t> widths = { 1, 4 };
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
  {
    widths.push_back(8);
  }
  if (__builtin_cpu_supports("avx512f"))
  {
    widths.push_back(16);
  }
#endif
  std::mt19937 random(5);
  std::uniform_real_distribution<float> base(1e-3f, 1.0f);
  std::uniform_real_distribution<float> exponent(0.0f, 128.0f);
  for (const std::size_t lanes : widths)
  {
    for (int trial = 0; trial < 200; ++trial)
    {
      float b[16];
      float e[16];
      float out[16];
      for (std::size_t i = 0; i < lanes; ++i)
      {
        b[i] = base(random);
        e[i] = exponent(random);
      }
      test::CompilerPowf(b, e, out, lanes);
      for (std::size_t i = 0; i < lanes; ++i)
      {
        const double expected = std::pow(static_cast<double>(b[i]), static_cast<double>(e[i]));
        ASSERT_NEAR(out[i], expected, 1e-6 * expected + 1e-30)
          << lanes << " lanes: " << b[i] << "^" << e[i];
      }
    }
  }
}

// The largest channel difference between two sources' colors before rounding, over a random
// one-light frame of `seed`.
double LargestDifference(unsigned seed, test::PowerSource a, test::PowerSource b)
{
  std::mt19937 random(seed);
  FrameBuffer frame;
  frame.Resize(96, 64);
  const test::RandomFrame scene = test::MakeRandomFrame(frame, random, 1);
  ShadingKernel kernel;
  kernel.Prepare(frame, scene.lights, scene.settings, scene.view);
  const PixelRect all{ 0, 0, frame.Width(), frame.Height() };
  LinearImage first(frame.Width(), frame.Height());
  LinearImage second(frame.Width(), frame.Height());
  test::ShadeRect(kernel, frame, all, a, &first);
  test::ShadeRect(kernel, frame, all, b, &second);
  double worst = 0.0;
  for (std::size_t i = 0; i < frame.PixelCount(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, static_cast<double>(std::abs(first.Data(c)[i] - second.Data(c)[i])));
    }
  }
  return worst;
}

// The random frames' one light has a color of at most 1.5 and their specular colors are at
// most 0.8: an s^n error e moves a color by 1.2 e at most.
constexpr double ColorScale = 1.5 * 0.8;

TEST(ShadingKernel, PowBasedSourcesAgreeWithTheTableWithinItsBound)
{
  const double bound = SpecularTable().ErrorBound();
  for (auto source : { test::PowerSource::StdPow, test::PowerSource::VectorExpLog,
         test::PowerSource::PolynomialExpLog, test::PowerSource::CompilerPowf })
  {
    for (unsigned seed : { 11u, 12u })
    {
      EXPECT_LE(
        LargestDifference(seed, test::PowerSource::Table, source), ColorScale * bound + 1e-5)
        << "source " << static_cast<int>(source) << ", seed " << seed;
    }
  }
}

// Rows with a compact form take it (on x86 targets of 8 lanes or more), the others the octave
// form: the two sources must agree within the two forms' bounds over a random frame's many
// materials.
TEST(ShadingKernel, CompactAndOctaveFormsAgreeWithinTheirBounds)
{
  const SpecularTable table;
  const double bound = table.OctaveErrorBound() + SpecularTable::CompactErrorBound;
  for (unsigned seed : { 11u, 12u, 13u })
  {
    EXPECT_LE(LargestDifference(seed, test::PowerSource::Table, test::PowerSource::OctaveTable),
      ColorScale * bound + 1e-5)
      << "seed " << seed;
  }
}

// The polynomial pow's own bound (PowerSources.cxx: 2.44e-4), against std::pow on the frames of
// several seeds: it must hold where the table's looser bound would hide a mistake.
TEST(ShadingKernel, PolynomialExpLogStaysWithinItsBoundOfStdPow)
{
  constexpr double PolynomialBound = 2.44e-4;
  double worst = 0.0;
  for (unsigned seed = 1; seed <= 6; ++seed)
  {
    worst = std::max(worst,
      LargestDifference(seed, test::PowerSource::StdPow, test::PowerSource::PolynomialExpLog));
  }
  EXPECT_LE(worst, ColorScale * PolynomialBound + 2e-6);
  EXPECT_GT(worst, 0.0) << "the two sources should not be the same computation";
}
} // namespace

#include "AllocationCounter.h"

namespace
{
TEST(ShadingKernel, SteadyStateFramesAllocateNothing)
{
  std::mt19937 random(21);
  tableshade::FrameBuffer frame;
  frame.Resize(128, 96);
  const tableshade::test::RandomFrame scene = tableshade::test::MakeRandomFrame(frame, random, 8);
  tableshade::ShadingKernel kernel;
  tableshade::ThreadPool pool(2);
  kernel.Prepare(frame, scene.lights, scene.settings, scene.view);
  kernel.Shade(frame, pool);
  const std::size_t before = tableshade::test::AllocationCount();
  for (int i = 0; i < 10; ++i)
  {
    frame.Resize(128, 96);
    kernel.Prepare(frame, scene.lights, scene.settings, scene.view);
    kernel.Shade(frame, pool);
  }
  EXPECT_EQ(tableshade::test::AllocationCount() - before, 0u);
}
} // namespace
