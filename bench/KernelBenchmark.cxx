// SPDX-License-Identifier: BSD-3-Clause
// The shading kernel at 1920x1080: the table against pow-based s^n inside the same vectorised
// kernel, on one thread and on all, with 1, 4 and 8 lights; and the table's resolution.
#include "PowerSources.h"
#include "ShadingKernel.h"
#include "SyntheticScene.h"

#include <benchmark/benchmark.h>
#include <hwy/targets.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace
{
using tableshade::FrameBuffer;
using tableshade::Light;
using tableshade::ShadingKernel;
using Source = tableshade::test::PowerSource;

// The sphere scene's lights, completed with directional lights to `count`.
std::vector<Light> LightsFor(const tableshade::test::SyntheticScene& scene, int count)
{
  std::vector<Light> lights(scene.lights.begin(), scene.lights.begin() + std::min<int>(count, 3));
  for (int i = static_cast<int>(lights.size()); i < count; ++i)
  {
    Light light;
    const float angle = 0.7f * static_cast<float>(i);
    light.direction = { std::cos(angle), std::sin(angle), 1.2f };
    light.color = glm::vec3(0.8f / static_cast<float>(count));
    lights.push_back(light);
  }
  return lights;
}

struct Frame
{
  FrameBuffer buffer;
  tableshade::test::SyntheticScene scene;
  double covered = 0.0;

  Frame(int width, int height, int tableResolution)
    : buffer(tableResolution)
  {
    this->buffer.Resize(width, height);
    this->scene = tableshade::test::MakeSphereScene(this->buffer);
    std::size_t covered = 0;
    for (int y = 0; y < height; ++y)
    {
      for (int x = 0; x < width; ++x)
      {
        covered += this->buffer.Pixel(x, y).covered ? 1 : 0;
      }
    }
    this->covered = static_cast<double>(covered) / static_cast<double>(this->buffer.PixelCount());
  }
};

// Largest per-channel difference between two sources' colors before rounding, in 1/255.
double MaxDifference(Frame& frame, ShadingKernel& kernel, Source a, Source b)
{
  tableshade::SerialRunner serial;
  tableshade::LinearImage first(frame.buffer.Width(), frame.buffer.Height());
  tableshade::LinearImage second(frame.buffer.Width(), frame.buffer.Height());
  tableshade::test::Shade(kernel, frame.buffer, serial, a, &first);
  tableshade::test::Shade(kernel, frame.buffer, serial, b, &second);
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    for (std::size_t i = 0; i < frame.buffer.PixelCount(); ++i)
    {
      worst = std::max(worst, static_cast<double>(std::abs(first.Data(c)[i] - second.Data(c)[i])));
    }
  }
  return worst * 255.0;
}

void ShadeFrame(benchmark::State& state, Source source,
  const tableshade::ShadingSettings& settings = tableshade::ShadingSettings{})
{
  const int lights = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  static Frame frame(1920, 1080, tableshade::SpecularTable::DefaultResolution);
  ShadingKernel kernel;
  kernel.Prepare(frame.buffer, LightsFor(frame.scene, lights), settings, frame.scene.view);
  std::unique_ptr<tableshade::TaskRunner> runner;
  if (threads == 1)
  {
    runner = std::make_unique<tableshade::SerialRunner>();
  }
  else
  {
    runner = std::make_unique<tableshade::ThreadPool>(threads);
  }
  for (auto _ : state)
  {
    tableshade::test::Shade(kernel, frame.buffer, *runner, source);
    benchmark::DoNotOptimize(frame.buffer.Output()[0]);
  }
  const double pixels = static_cast<double>(frame.buffer.PixelCount());
  state.counters["Mpixel/s"] =
    benchmark::Counter(pixels * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["covered%"] = 100.0 * frame.covered;
  state.counters["threads"] = threads;
  state.counters["bytes/pixel"] = static_cast<double>(FrameBuffer::BytesPerPixel);
  if (source != Source::Table)
  {
    state.counters["maxdiff/255"] = MaxDifference(frame, kernel, Source::Table, source);
  }
}

void BM_Table(benchmark::State& state)
{
  ShadeFrame(state, Source::Table);
}
void BM_OctaveTable(benchmark::State& state)
{
  ShadeFrame(state, Source::OctaveTable);
}

void BM_StdPow(benchmark::State& state)
{
  ShadeFrame(state, Source::StdPow);
}
void BM_VectorExpLog(benchmark::State& state)
{
  ShadeFrame(state, Source::VectorExpLog);
}
void BM_PolynomialExpLog(benchmark::State& state)
{
  ShadeFrame(state, Source::PolynomialExpLog);
}
void BM_CompilerPowf(benchmark::State& state)
{
  ShadeFrame(state, Source::CompilerPowf);
}

void LightsAndThreads(benchmark::internal::Benchmark* b)
{
  const int all = static_cast<int>(std::max(2u, std::thread::hardware_concurrency()));
  std::vector<int> threadCounts = { 1, 2 };
  if (all > 2)
  {
    threadCounts.push_back(all);
  }
  for (int lights : { 1, 4, 8 })
  {
    for (int threads : threadCounts)
    {
      b->Args({ lights, threads });
    }
  }
  b->ArgNames({ "lights", "threads" })->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK(BM_Table)->Apply(LightsAndThreads);
BENCHMARK(BM_OctaveTable)->Apply(LightsAndThreads);
BENCHMARK(BM_StdPow)->Apply(LightsAndThreads);
BENCHMARK(BM_VectorExpLog)->Apply(LightsAndThreads);
BENCHMARK(BM_PolynomialExpLog)->Apply(LightsAndThreads);
BENCHMARK(BM_CompilerPowf)->Apply(LightsAndThreads);

// The same frame seen from infinity (VTK's headlight case, LocalViewer off): a directional
// light's halfway vector is then the same at every pixel. One thread.
tableshade::ShadingSettings ViewerAtInfinity()
{
  tableshade::ShadingSettings settings;
  settings.localViewer = false;
  return settings;
}
void BM_TableViewerAtInfinity(benchmark::State& state)
{
  ShadeFrame(state, Source::Table, ViewerAtInfinity());
}
void BM_VectorExpLogViewerAtInfinity(benchmark::State& state)
{
  ShadeFrame(state, Source::VectorExpLog, ViewerAtInfinity());
}
void BM_PolynomialExpLogViewerAtInfinity(benchmark::State& state)
{
  ShadeFrame(state, Source::PolynomialExpLog, ViewerAtInfinity());
}
void BM_CompilerPowfViewerAtInfinity(benchmark::State& state)
{
  ShadeFrame(state, Source::CompilerPowf, ViewerAtInfinity());
}
void LightsOneThread(benchmark::internal::Benchmark* b)
{
  for (int lights : { 1, 4, 8 })
  {
    b->Args({ lights, 1 });
  }
  b->ArgNames({ "lights", "threads" })->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK(BM_TableViewerAtInfinity)->Apply(LightsOneThread);
BENCHMARK(BM_VectorExpLogViewerAtInfinity)->Apply(LightsOneThread);
BENCHMARK(BM_PolynomialExpLogViewerAtInfinity)->Apply(LightsOneThread);
BENCHMARK(BM_CompilerPowfViewerAtInfinity)->Apply(LightsOneThread);

// Scaling: 720p, 1080p, 4K, four lights, one thread.
void BM_Resolution(benchmark::State& state)
{
  Frame frame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
    tableshade::SpecularTable::DefaultResolution);
  ShadingKernel kernel;
  kernel.Prepare(
    frame.buffer, LightsFor(frame.scene, 4), tableshade::ShadingSettings{}, frame.scene.view);
  tableshade::SerialRunner serial;
  for (auto _ : state)
  {
    kernel.Shade(frame.buffer, serial);
  }
  state.counters["Mpixel/s"] =
    benchmark::Counter(static_cast<double>(frame.buffer.PixelCount()) * 1e-6,
      benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Resolution)
  ->Args({ 1280, 720 })
  ->Args({ 1920, 1080 })
  ->Args({ 3840, 2160 })
  ->ArgNames({ "width", "height" })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

// Table resolution against speed and the table's error (bounds, and measured at n = 128). The
// resolution sets the octave form; the compact form, which the table source takes on AVX2 and
// AVX-512, has 16 pieces at every resolution.
void ShadeAtResolution(benchmark::State& state, Source source)
{
  const int resolution = static_cast<int>(state.range(0));
  Frame frame(1920, 1080, resolution);
  ShadingKernel kernel;
  kernel.Prepare(
    frame.buffer, LightsFor(frame.scene, 4), tableshade::ShadingSettings{}, frame.scene.view);
  tableshade::SerialRunner serial;
  for (auto _ : state)
  {
    tableshade::test::Shade(kernel, frame.buffer, serial, source);
  }
  tableshade::SpecularTable& table = frame.buffer.Table();
  const auto row = table.RowFor(128.0f);
  // The shape the dispatched target's kernel takes (the wide one where it takes none).
  const auto shape = tableshade::test::TablePowersCompactShape().value_or(
    tableshade::SpecularTable::CompactShape::Wide);
  double compact = 0.0;
  double octave = 0.0;
  for (int i = 0; i <= 1 << 20; ++i)
  {
    const float s = static_cast<float>(i) / static_cast<float>(1 << 20);
    const double exact = std::pow(double(s), 128.0);
    compact = std::max(compact, std::abs(static_cast<double>(table.Lookup(s, row, shape)) - exact));
    octave = std::max(octave, std::abs(static_cast<double>(table.OctaveLookup(s, row)) - exact));
  }
  state.counters["octave_bound/255"] = table.OctaveErrorBound() * 255.0;
  state.counters["octave128/255"] = octave * 255.0;
  state.counters["compact128/255"] = compact * 255.0;
  state.counters["bytes/row"] = static_cast<double>(table.BytesPerRow());
}
void BM_TableResolution(benchmark::State& state)
{
  ShadeAtResolution(state, Source::Table);
}
void BM_OctaveTableResolution(benchmark::State& state)
{
  ShadeAtResolution(state, Source::OctaveTable);
}
void TableResolutions(benchmark::internal::Benchmark* b)
{
  for (int resolution : { 256, 512, 1024, 4096, 16384 })
  {
    b->Arg(resolution);
  }
  b->ArgName("resolution")->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK(BM_OctaveTableResolution)->Apply(TableResolutions);
BENCHMARK(BM_TableResolution)->Apply(TableResolutions);

// TABLESHADE_BENCH_TARGET=AVX2 (SSE4, SCALAR, ...: Highway's target names) runs every benchmark
// on that one target, as a CPU without the wider ones would; the run's context records it.
bool ChooseHighwayTarget()
{
  const char* wanted = std::getenv("TABLESHADE_BENCH_TARGET");
  if (wanted != nullptr && *wanted != '\0')
  {
    bool found = false;
    for (const std::int64_t target : hwy::SupportedAndGeneratedTargets())
    {
      if (std::string(hwy::TargetName(target)) == wanted)
      {
        hwy::SetSupportedTargetsForTest(target);
        hwy::GetChosenTarget().Update(hwy::SupportedTargets());
        found = true;
        break;
      }
    }
    if (!found)
    {
      std::fprintf(stderr, "this CPU or build has no Highway target %s\n", wanted);
      return false;
    }
  }
  // The dispatch takes the lowest bit: Highway numbers better targets lower.
  const std::int64_t usable = hwy::SupportedTargets() & HWY_TARGETS;
  benchmark::AddCustomContext("highway_target", hwy::TargetName(usable & -usable));
  return true;
}
} // namespace

int main(int argc, char** argv)
{
  if (!ChooseHighwayTarget())
  {
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
