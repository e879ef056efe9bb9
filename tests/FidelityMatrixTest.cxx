// SPDX-License-Identifier: BSD-3-Clause
// The configuration matrix of issue 26: the pass against VTK's own image of the same scene, over
// the factors users meet (projection, lights, multisamples, representations, coloring, culling,
// mappers, translucency, axes, clipping ranges, material edge cases), each against a base scene,
// plus the pairs that interact. The base is a real mesh with concave folds (the Stanford bunny)
// beside a sphere, in VTK's look (SetSpecularModelToAsVTK).
//
// A cell outside SPEC's tolerance fails, unless it is a known gap of issue 26 (KnownGap below):
// then it is measured, reported and skipped; a known gap that comes within SPEC fails too, so
// the list cannot go stale.
#include "VtkStateCheck.h"
#include "WindowImage.h"
#include "vtkTableShadingPass.h"

#include <vtkActor.h>
#include <vtkAnnotatedCubeActor.h>
#include <vtkAssembly.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCompositeDataDisplayAttributes.h>
#include <vtkCompositePolyDataMapper2.h>
#include <vtkConeSource.h>
#include <vtkCubeAxesActor.h>
#include <vtkElevationFilter.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkLightKit.h>
#include <vtkMath.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPNGWriter.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolarAxesActor.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTexture.h>
#include <vtkTextureMapToSphere.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVersionMacros.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

namespace
{
using tableshade::test::Agreement;
using tableshade::test::CompareImages;
using tableshade::test::ExpectedShading;
using tableshade::test::GrabRGB;
using tableshade::test::WithinSpec;

enum class Lights
{
  Headlight,
  Kit,
  SceneLights,
  Spot
};

const char* LightsName(Lights lights)
{
  switch (lights)
  {
    case Lights::Headlight:
      return "Headlight";
    case Lights::Kit:
      return "Kit";
    case Lights::SceneLights:
      return "SceneLights";
    case Lights::Spot:
      return "Spot";
  }
  return "?";
}

vtkSmartPointer<vtkPolyData> Bunny()
{
  static vtkSmartPointer<vtkPolyData> bunny;
  if (bunny == nullptr)
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(TABLESHADE_DATA_DIR "/bunny.ply");
    // The scene's sphere, lights and axes are placed in the Stanford bunny's own coordinates
    // (about 0.16 wide, feet at y = 0.033); data/bunny.ply is 10 wide, feet at 0.
    vtkNew<vtkTransform> stanford;
    stanford->Translate(-0.017, 0.033, -0.0015);
    stanford->Scale(0.016, 0.016, 0.016);
    stanford->Translate(0.0048, 0.0, -0.0404);
    vtkNew<vtkTransformPolyDataFilter> toStanford;
    toStanford->SetInputConnection(reader->GetOutputPort());
    toStanford->SetTransform(stanford);
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(toStanford->GetOutputPort());
    normals->SplittingOff();
    vtkNew<vtkElevationFilter> elevation;
    elevation->SetInputConnection(normals->GetOutputPort());
    elevation->SetLowPoint(0.0, 0.03, 0.0);
    elevation->SetHighPoint(0.0, 0.19, 0.0);
    elevation->Update();
    bunny = vtkPolyData::SafeDownCast(elevation->GetOutput());
  }
  return bunny;
}

// An RGB image of `size`, bottom row first (as GrabRGB reads it), as a PNG.
void WritePng(const std::vector<unsigned char>& rgb, const int size[2], const std::string& file)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(size[0], size[1], 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::copy(rgb.begin(), rgb.end(), static_cast<unsigned char*>(image->GetScalarPointer()));
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(file.c_str());
  writer->Write();
}

// The renderers' background, 0.1, 0.2, 0.3, as VTK writes it.
constexpr unsigned char Background[3] = { 26, 51, 76 };

struct Scene
{
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkTableShadingPass> pass;
  vtkNew<vtkActor> bunny;
  vtkNew<vtkPolyDataMapper> bunnyMapper;
  vtkNew<vtkActor> sphere;
  vtkNew<vtkPolyDataMapper> sphereMapper;
  ExpectedShading expected;
  double clipping[2] = { 0.0, 0.0 };  // a clipping range of the cell's, or none
  const char* vtkOwnErrors = nullptr; // GL errors VTK itself reports in this scene

  Scene(int samples, bool parallel, Lights lights)
  {
    this->renderer->SetBackground(0.1, 0.2, 0.3);
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(samples);
    this->window->SetSize(320, 240);
    this->window->AddRenderer(this->renderer);
    this->renderer->GetActiveCamera()->SetParallelProjection(parallel);

    this->bunnyMapper->SetInputData(Bunny());
    this->bunnyMapper->ScalarVisibilityOff();
    this->bunny->SetMapper(this->bunnyMapper);
    this->bunny->GetProperty()->SetColor(0.85, 0.78, 0.62);
    vtkNew<vtkSphereSource> source;
    source->SetCenter(0.04, 0.11, 0.06);
    source->SetRadius(0.025);
    source->SetThetaResolution(32);
    source->SetPhiResolution(24);
    this->sphereMapper->SetInputConnection(source->GetOutputPort());
    this->sphere->SetMapper(this->sphereMapper);
    this->sphere->GetProperty()->SetColor(0.4, 0.6, 0.9);
    for (vtkActor* actor : { this->bunny.Get(), this->sphere.Get() })
    {
      actor->GetProperty()->SetAmbient(0.1);
      actor->GetProperty()->SetDiffuse(0.8);
      actor->GetProperty()->SetSpecular(0.5);
      actor->GetProperty()->SetSpecularPower(30.0);
      this->renderer->AddActor(actor);
    }
    this->AddLights(lights);
    this->pass->SetSpecularModelToAsVTK();
  }

  void AddLights(Lights lights)
  {
    switch (lights)
    {
      case Lights::Headlight:
        break; // the renderer's automatic headlight
      case Lights::Kit:
      {
        vtkNew<vtkLightKit> kit;
        kit->AddLightsToRenderer(this->renderer);
        break;
      }
      case Lights::SceneLights:
      {
        const double colors[2][3] = { { 1.0, 0.85, 0.7 }, { 0.5, 0.6, 1.0 } };
        const double positions[2][3] = { { 1.0, 1.0, 1.0 }, { -1.0, 0.3, 0.6 } };
        for (int i = 0; i < 2; ++i)
        {
          vtkNew<vtkLight> light;
          light->SetLightTypeToSceneLight();
          light->SetPosition(positions[i][0], positions[i][1], positions[i][2]);
          light->SetFocalPoint(0.0, 0.1, 0.0);
          light->SetColor(colors[i][0], colors[i][1], colors[i][2]);
          this->renderer->AddLight(light);
        }
        break;
      }
      case Lights::Spot:
      {
        vtkNew<vtkLight> spot;
        spot->SetLightTypeToSceneLight();
        spot->PositionalOn();
        spot->SetPosition(0.1, 0.3, 0.4);
        spot->SetFocalPoint(-0.02, 0.1, 0.0);
        spot->SetConeAngle(25.0);
        spot->SetExponent(2.0);
        spot->SetAttenuationValues(1.0, 0.5, 0.0);
        this->renderer->AddLight(spot);
        vtkNew<vtkLight> dim;
        dim->SetLightTypeToHeadlight();
        dim->SetIntensity(0.3);
        this->renderer->AddLight(dim);
        break;
      }
    }
  }

  void Frame()
  {
    this->renderer->ResetCamera();
    this->renderer->GetActiveCamera()->Azimuth(30.0);
    this->renderer->GetActiveCamera()->Elevation(15.0);
    if (this->clipping[1] > 0.0)
    {
      this->renderer->GetActiveCamera()->SetClippingRange(this->clipping);
    }
    else
    {
      this->renderer->ResetCameraClippingRange();
    }
  }

  // With TABLESHADE_FIDELITY_IMAGES=DIR set, each cell's two images go to DIR as PNGs, to be
  // looked at side by side (tableshade diff).
  void Dump(const std::vector<unsigned char>& rgb, const char* which)
  {
    const char* folder = std::getenv("TABLESHADE_FIDELITY_IMAGES");
    if (folder == nullptr || *folder == '\0')
    {
      return;
    }
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    WritePng(rgb, this->window->GetSize(),
      std::string(folder) + "/" + name.substr(name.rfind('/') + 1) + "_" + which + ".png");
  }

  // The pass's image against VTK's own, with what the pass shaded checked against what VTK
  // covered.
  Agreement Compare(::testing::AssertionResult& shaded)
  {
    this->Frame();
    std::optional<tableshade::test::ScopedVtkOwnGlErrors> vtkErrors;
    if (this->vtkOwnErrors != nullptr)
    {
      vtkErrors.emplace(this->vtkOwnErrors);
    }
    this->renderer->SetPass(nullptr);
    // Twice: vtkPolarAxesActor lays its labels out from the frame before (its first frame
    // differs from its second by 229/255 on 3 pixels), and the pass's frame comes after these.
    this->window->Render();
    this->window->Render();
    const std::vector<unsigned char> native = GrabRGB(this->window);
    // At extreme clipping ranges VTK's 24-bit depth cannot tell its surfaces from the far
    // plane: there the pixels unlike the background are the ones VTK drew.
    const long vtkCovered = this->clipping[1] > 0.0
      ? UnlikeBackground(native)
      : tableshade::test::CoveredPixels(this->renderer);
    this->renderer->SetPass(this->pass);
    this->window->Render();
    const std::vector<unsigned char> table = GrabRGB(this->window);
    shaded = tableshade::test::ShadedWhatVtkCovered(this->pass, vtkCovered, this->expected);
    this->Dump(table, "pass");
    this->Dump(native, "vtk");
    return CompareImages(table, native, Background);
  }

  static long UnlikeBackground(const std::vector<unsigned char>& rgb)
  {
    long count = 0;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
    {
      count +=
        rgb[i] != Background[0] || rgb[i + 1] != Background[1] || rgb[i + 2] != Background[2];
    }
    return count;
  }
};

// The bunny at SpecularPower 0. VTK 9.1's shaders take pow(max(0.0, s), SpecularPower), which is
// then pow(0, 0) where s <= 0: undefined in GLSL, so VTK 9.1's own image there is the driver's,
// and the pass As VTK leaves the bunny's color to VTK (only the sphere is lit). VTK 9.2 takes
// max(1e-6, s) (headlight) and max(1e-5, s) (other lights), giving 1, as the pass does.
void BunnyOfSpecularPowerZero(Scene& scene)
{
  scene.bunny->GetProperty()->SetSpecularPower(0.0);
  scene.bunny->GetProperty()->SetSpecular(0.3);
#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 2, 0)
  scene.expected.lit = 0.01;
#endif
}

// A cell's change to the base scene.
using Change = std::function<void(Scene&)>;

struct Cell
{
  std::string name;
  int samples;
  bool parallel;
  Lights lights;
  Change change;
  const char* knownGap; // issue 26's item, or nullptr where the cell must meet SPEC
};

// SPEC: FXAA's yes/no edge decisions turn a 1/255 difference into up to about 21/255 at a few
// pixels, so with FXAA on a cell allows 24/255 there, and still 99.5% within 1/255.
::testing::AssertionResult WithinFxaaTolerance(const Agreement& agreement)
{
  if (agreement.maxDifference <= 24 && agreement.shareWithin1 >= 99.5 && agreement.compared > 2000)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
    << "FXAA on: max " << agreement.maxDifference << "/255, " << agreement.shareWithin1
    << "% within 1/255 of " << agreement.compared << " pixels";
}

// gtest prints a cell by its name.
void PrintTo(const Cell& cell, std::ostream* out)
{
  *out << cell.name;
}

void RunCell(const Cell& cell)
{
  Scene scene(cell.samples, cell.parallel, cell.lights);
  if (cell.change)
  {
    cell.change(scene);
  }
  ::testing::AssertionResult shaded = ::testing::AssertionSuccess();
  const Agreement agreement = scene.Compare(shaded);
  if (scene.pass->GetLastMultisamples() < cell.samples)
  {
    GTEST_SKIP() << "the window has " << scene.pass->GetLastMultisamples() << " samples, not the "
                 << cell.samples << " asked for";
  }
  const ::testing::AssertionResult spec =
    scene.renderer->GetUseFXAA() ? WithinFxaaTolerance(agreement) : WithinSpec(agreement, 2000);
  std::printf("fidelity %s: %d samples, max %d/255, %.3f%% of %ld covered pixels within 1/255, "
              "%lld pixels table-shaded%s\n",
    cell.name.c_str(), scene.pass->GetLastMultisamples(), agreement.maxDifference,
    agreement.shareWithin1, agreement.compared,
    static_cast<long long>(scene.pass->GetLastCoveredPixels()), spec && shaded ? "" : " (outside)");
  const bool within = spec && shaded;
  if (cell.knownGap != nullptr)
  {
    EXPECT_FALSE(within) << "the known gap '" << cell.knownGap
                         << "' now meets SPEC: take it off the matrix's list";
    if (!within)
    {
      GTEST_SKIP() << "known gap of issue 26 (" << cell.knownGap << "): max "
                   << agreement.maxDifference << "/255, " << agreement.shareWithin1
                   << "% within 1/255" << (shaded ? "" : "; ") << (shaded ? "" : shaded.message());
    }
    return;
  }
  EXPECT_TRUE(spec) << cell.name;
  EXPECT_TRUE(shaded) << cell.name;
}

// The bunny colored by direct RGB point scalars, channel c varying over `spread[c]` values from
// `base[c]` (blue downwards).
void UseDirectColors(Scene& scene, const std::array<int, 3>& base, const std::array<int, 3>& spread)
{
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(Bunny());
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < copy->GetNumberOfPoints(); ++i)
  {
    rgb->InsertNextTuple3(base[0] + (i * 37) % spread[0], base[1] + (i * 11) % spread[1],
      base[2] - (i * 7) % spread[2]);
  }
  copy->GetPointData()->SetScalars(rgb);
  scene.bunnyMapper->SetInputData(copy);
  scene.bunnyMapper->ScalarVisibilityOn();
  scene.bunnyMapper->SetColorModeToDirectScalars();
}

// Multisampled, an edge pixel's vertex colors are extrapolated past its triangle (GL
// interpolates at the pixel's centre), beyond [0, 1] at times: such fragments keep VTK's own
// color, unlit, a few pixels of the cells with vertex colors.
void VertexColorsAside(Scene& scene)
{
  scene.expected.lit = 0.99;
}

void SetRepresentation(Scene& scene, int representation)
{
  for (vtkActor* actor : { scene.bunny.Get(), scene.sphere.Get() })
  {
    actor->GetProperty()->SetRepresentation(representation);
  }
}

std::vector<Cell> Cells()
{
  std::vector<Cell> cells;
  const Lights allLights[] = { Lights::Headlight, Lights::Kit, Lights::SceneLights, Lights::Spot };
  // Projection x lights x multisamples: the pairs that interact. A cell of 8 samples runs where
  // the GL gives a window 8 (llvmpipe gives 4: skipped there).
  for (int samples : { 0, 4, 8 })
  {
    for (bool parallel : { false, true })
    {
      for (Lights lights : allLights)
      {
        cells.push_back({ std::string(parallel ? "Parallel" : "Perspective") + LightsName(lights) +
            "Msaa" + std::to_string(samples),
          samples, parallel, lights, nullptr, nullptr });
      }
    }
  }
  // Representations x multisamples.
  struct Representation
  {
    const char* name;
    Change change;
    const char* gap;
  };
  const Representation representations[] = {
    { "Flat", [](Scene& s) { s.bunny->GetProperty()->SetInterpolationToFlat(); }, nullptr },
    { "SurfaceWithEdges",
      [](Scene& s)
      {
        s.bunny->GetProperty()->EdgeVisibilityOn();
        s.bunny->GetProperty()->SetEdgeColor(0.2, 0.2, 0.2);
      },
      nullptr },
    { "Wireframe", [](Scene& s) { SetRepresentation(s, VTK_WIREFRAME); }, nullptr },
    { "Points",
      [](Scene& s)
      {
        SetRepresentation(s, VTK_POINTS);
        s.bunny->GetProperty()->SetPointSize(3.0);
      },
      nullptr },
    { "PointsAsSpheres",
      [](Scene& s)
      {
        SetRepresentation(s, VTK_POINTS);
        s.bunny->GetProperty()->SetPointSize(6.0);
        s.bunny->GetProperty()->RenderPointsAsSpheresOn();
      },
      nullptr },
    { "LinesAsTubes",
      [](Scene& s)
      {
        SetRepresentation(s, VTK_WIREFRAME);
        s.bunny->GetProperty()->SetLineWidth(4.0);
        s.bunny->GetProperty()->RenderLinesAsTubesOn();
      },
      nullptr },
  };
  for (int samples : { 0, 4, 8 })
  {
    for (const Representation& r : representations)
    {
      cells.push_back({ std::string(r.name) + "Msaa" + std::to_string(samples), samples, false,
        Lights::Kit, r.change, samples > 0 ? r.gap : nullptr });
    }
  }
  // Imposters under a positional light: their points are where VTK's shader puts them (a
  // sprite's centre, a tube's quad), not on the pixel's ray.
  for (const Representation& r : representations)
  {
    const std::string name = r.name;
    if (name == "PointsAsSpheres" || name == "LinesAsTubes")
    {
      cells.push_back({ name + "SpotMsaa0", 0, false, Lights::Spot, r.change, nullptr });
    }
  }
  // Large sprites, where the centre VTK lights them at is far from the pixel.
  const Change largeSprites = [](Scene& s)
  {
    SetRepresentation(s, VTK_POINTS);
    s.bunny->GetProperty()->SetPointSize(30.0);
    s.bunny->GetProperty()->RenderPointsAsSpheresOn();
  };
  // Sprites of eight sizes in one frame: one more than the frame's sprite classes, so the last
  // steps aside.
  const Change manySizes = [](Scene& s)
  {
    SetRepresentation(s, VTK_POINTS);
    s.bunny->GetProperty()->SetPointSize(4.0);
    s.bunny->GetProperty()->RenderPointsAsSpheresOn();
    for (int k = 1; k < 8; ++k)
    {
      vtkNew<vtkSphereSource> source;
      source->SetCenter(-0.09 + 0.026 * k, 0.2, 0.02);
      source->SetRadius(0.01);
      source->SetThetaResolution(6);
      source->SetPhiResolution(4);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(source->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetRepresentationToPoints();
      actor->GetProperty()->SetPointSize(4.0f + 4.0f * k);
      actor->GetProperty()->RenderPointsAsSpheresOn();
      actor->GetProperty()->SetSpecular(0.5);
      actor->GetProperty()->SetSpecularPower(30.0);
      s.renderer->AddActor(actor);
    }
    // The largest size, without a class, keeps VTK's own color, unlit.
    s.expected.lit = 0.5;
  };
  for (int samples : { 0, 4 })
  {
    for (Lights lights : { Lights::Kit, Lights::Spot })
    {
      cells.push_back({ std::string("LargePointsAsSpheres") + LightsName(lights) + "Msaa" +
          std::to_string(samples),
        samples, false, lights, largeSprites, nullptr });
    }
    cells.push_back({ "PointsAsSpheresOfEightSizesSpotMsaa" + std::to_string(samples), samples,
      false, Lights::Spot, manySizes, nullptr });
  }
  // Each other factor against the base (perspective, light kit), with and without samples.
  struct Factor
  {
    const char* name;
    Change change;
    const char* gap;
  };
  const Factor factors[] = {
    { "PointScalarsLookupTable",
      [](Scene& s)
      {
        s.bunnyMapper->ScalarVisibilityOn();
        s.bunnyMapper->SetScalarRange(0.0, 1.0);
        VertexColorsAside(s);
      },
      nullptr },
    { "CellScalars",
      [](Scene& s)
      {
        vtkNew<vtkPolyData> copy;
        copy->ShallowCopy(Bunny());
        vtkNew<vtkFloatArray> values;
        values->SetName("CellIndex");
        for (vtkIdType i = 0; i < copy->GetNumberOfCells(); ++i)
        {
          values->InsertNextValue(static_cast<float>(i % 97) / 96.0f);
        }
        copy->GetCellData()->SetScalars(values);
        s.bunnyMapper->SetInputData(copy);
        s.bunnyMapper->ScalarVisibilityOn();
        s.bunnyMapper->SetScalarModeToUseCellData();
        s.bunnyMapper->SetScalarRange(0.0, 1.0);
      },
      nullptr },
    { "DirectRgbScalars",
      [](Scene& s)
      {
        UseDirectColors(s, { 100, 90, 200 }, { 156, 160, 120 });
        VertexColorsAside(s);
      },
      nullptr },
    { "DirectRgbScalarsMidRange",
      [](Scene& s)
      {
        UseDirectColors(s, { 110, 100, 120 }, { 40, 40, 40 });
        VertexColorsAside(s);
      },
      nullptr },
    { "Texture",
      [](Scene& s)
      {
        vtkNew<vtkTextureMapToSphere> map;
        map->SetInputData(Bunny());
        map->PreventSeamOff();
        s.bunnyMapper->SetInputConnection(map->GetOutputPort());
        vtkNew<vtkImageData> image;
        image->SetDimensions(8, 8, 1);
        image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
        auto* texels = static_cast<unsigned char*>(image->GetScalarPointer());
        for (int i = 0; i < 64; ++i)
        {
          const bool dark = ((i % 8) + (i / 8)) % 2 == 0;
          texels[3 * i] = dark ? 90 : 240;
          texels[3 * i + 1] = dark ? 120 : 230;
          texels[3 * i + 2] = dark ? 160 : 200;
        }
        vtkNew<vtkTexture> texture;
        texture->SetInputData(image);
        s.bunny->SetTexture(texture);
      },
      nullptr },
    { "BackfaceCulling", [](Scene& s) { s.bunny->GetProperty()->BackfaceCullingOn(); }, nullptr },
    { "TwoSidedLightingOff", [](Scene& s) { s.renderer->TwoSidedLightingOff(); }, nullptr },
    { "UserTransform",
      [](Scene& s)
      {
        vtkNew<vtkTransform> transform;
        transform->RotateZ(20.0);
        transform->Scale(1.0, 1.3, 0.8);
        s.bunny->SetUserTransform(transform);
      },
      nullptr },
    { "Glyph3DMapper",
      [](Scene& s)
      {
        vtkNew<vtkSphereSource> points;
        points->SetCenter(0.0, 0.1, 0.0);
        points->SetRadius(0.06);
        points->SetThetaResolution(10);
        points->SetPhiResolution(8);
        vtkNew<vtkConeSource> cone;
        cone->SetResolution(12);
        cone->SetHeight(0.02);
        cone->SetRadius(0.007);
        vtkNew<vtkGlyph3DMapper> glyphs;
        glyphs->SetInputConnection(points->GetOutputPort());
        glyphs->SetSourceConnection(cone->GetOutputPort());
        glyphs->SetOrientationArray("Normals");
        glyphs->ScalarVisibilityOff();
        s.sphere->SetMapper(glyphs);
      },
      nullptr },
    { "CompositeBlocksWithTheirOwnColors",
      [](Scene& s)
      {
        vtkNew<vtkMultiBlockDataSet> blocks;
        vtkNew<vtkSphereSource> a;
        a->SetCenter(0.06, 0.12, 0.04);
        a->SetRadius(0.02);
        a->Update();
        vtkNew<vtkSphereSource> b;
        b->SetCenter(-0.06, 0.14, 0.02);
        b->SetRadius(0.02);
        b->Update();
        blocks->SetBlock(0, a->GetOutput());
        blocks->SetBlock(1, b->GetOutput());
        vtkNew<vtkCompositePolyDataMapper2> mapper;
        mapper->SetInputDataObject(blocks);
        vtkNew<vtkCompositeDataDisplayAttributes> attributes;
        mapper->SetCompositeDataDisplayAttributes(attributes);
        mapper->SetBlockColor(1, 0.9, 0.3, 0.2);
        mapper->SetBlockColor(2, 0.2, 0.8, 0.3);
        s.sphere->SetMapper(mapper);
      },
      nullptr },
    { "OpaqueWithTranslucent",
      [](Scene& s)
      {
        s.sphere->GetProperty()->SetOpacity(0.4);
        s.expected.covered = 0.5; // the translucent sphere is VTK's to draw
      },
      nullptr },
    { "SpecularPowerZero", BunnyOfSpecularPowerZero, nullptr },
    { "SpecularPowerOne", [](Scene& s) { s.bunny->GetProperty()->SetSpecularPower(1.0); },
      nullptr },
    { "FXAA",
      [](Scene& s)
      {
        s.renderer->UseFXAAOn();
        if (s.window->GetMultiSamples() > 0)
        {
          s.vtkOwnErrors = "VTK 9.2's FXAA in a multisampled window";
        }
      },
      nullptr },
    { "CubeAxes",
      [](Scene& s)
      {
        vtkNew<vtkCubeAxesActor> axes;
        axes->SetBounds(Bunny()->GetBounds());
        axes->SetCamera(s.renderer->GetActiveCamera());
        axes->DrawXGridlinesOn();
        s.renderer->AddActor(axes);
        s.expected.covered = 0.5; // axes are lines and text, VTK's to draw
      },
      nullptr },
    { "PolarAxes",
      [](Scene& s)
      {
        vtkNew<vtkPolarAxesActor> axes;
        axes->SetPole(0.0, 0.1, 0.0);
        axes->SetMaximumRadius(0.1);
        axes->SetCamera(s.renderer->GetActiveCamera());
        s.renderer->AddActor(axes);
        s.expected.covered = 0.5;
      },
      nullptr },
    { "AxesActor",
      [](Scene& s)
      {
        vtkNew<vtkAxesActor> axes;
        axes->SetTotalLength(0.05, 0.05, 0.05);
        axes->AxisLabelsOff();
        s.renderer->AddActor(axes);
        // Its parts do not take the pass's keys: it is VTK's to draw.
        s.expected.covered = 0.5;
      },
      nullptr },
    { "AxesActorInAnAssembly",
      [](Scene& s)
      {
        // The assembly hands the pass's keys to the axes, which do not hand them on: the whole
        // assembly is VTK's to draw.
        vtkNew<vtkAxesActor> axes;
        axes->SetTotalLength(0.05, 0.05, 0.05);
        axes->AxisLabelsOff();
        vtkNew<vtkAssembly> assembly;
        assembly->AddPart(axes);
        s.renderer->AddActor(assembly);
        s.expected.covered = 0.5;
      },
      nullptr },
    { "AnnotatedCubeActor",
      [](Scene& s)
      {
        // A unit cube (its parts take neither the actor's scale nor its position), VTK's to
        // draw like vtkAxesActor: it hides all but the bunny's ears.
        vtkNew<vtkAnnotatedCubeActor> cube;
        cube->SetTextEdgesVisibility(true);
        s.renderer->AddActor(cube);
        s.expected.covered = 0.005;
      },
      nullptr },
  };
  for (int samples : { 0, 4 })
  {
    for (const Factor& f : factors)
    {
      cells.push_back({ std::string(f.name) + "Msaa" + std::to_string(samples), samples, false,
        Lights::Kit, f.change, f.gap });
    }
  }
  // SpecularPower 0 under the headlight alone: VTK 9.2 adds pow(max(1e-6, N.z), 0) = 1 on every
  // pixel.
  for (int samples : { 0, 4 })
  {
    cells.push_back({ "HeadlightSpecularPowerZeroMsaa" + std::to_string(samples), samples, false,
      Lights::Headlight, BunnyOfSpecularPowerZero, nullptr });
  }
  // Clipping ranges, with a positional light: positions come from the depth.
  const double ranges[][2] = { { 1e-5, 1e3 }, { 1e-6, 1e6 }, { 1e-9, 1e12 } };
  for (int samples : { 0, 4 })
  {
    for (int r = 0; r < 3; ++r)
    {
      const double nearPlane = ranges[r][0];
      const double farPlane = ranges[r][1];
      cells.push_back({ "ClippingRange" + std::to_string(r) + "Msaa" + std::to_string(samples),
        samples, false, Lights::Spot,
        [nearPlane, farPlane](Scene& s)
        {
          s.clipping[0] = nearPlane;
          s.clipping[1] = farPlane;
        },
        nullptr });
    }
  }
  return cells;
}

class FidelityMatrix : public ::testing::TestWithParam<Cell>
{
};

TEST_P(FidelityMatrix, PassAgainstVtk)
{
  RunCell(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Cells, FidelityMatrix, ::testing::ValuesIn(Cells()),
  [](const ::testing::TestParamInfo<Cell>& info) { return info.param.name; });

// A surface that turns slowly through a light's terminator, as terrain does under a low sun:
// here every normal lies within 2e-4 of the plane the light grazes. VTK gates each light's
// specular term on the side of the terminator (sign(N.L)); with the light behind, the term
// there is 0.35 of the light, a step the G-buffer's 16-bit normal must not move to either side.
// With the rounded normal, the step moved by a few pixels: 65/255, 93.4% within 1/255.
// Parameters: the samples, and whether the light is positional (4 away, in the plane, whose
// every point it then grazes too).
class TerminatorStep : public ::testing::TestWithParam<std::tuple<int, bool>>
{
};

TEST_P(TerminatorStep, KeepsVtksSideOfEachLightsTerminator)
{
  const double angle = vtkMath::RadiansFromDegrees(37.0);
  const double toLight[3] = { std::cos(angle), 0.0, -std::sin(angle) };
  const double normal[3] = { std::sin(angle), 0.0, std::cos(angle) };
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-std::cos(angle), -1.0, std::sin(angle));
  plane->SetPoint1(std::cos(angle), -1.0, -std::sin(angle));
  plane->SetPoint2(-std::cos(angle), 1.0, std::sin(angle));
  plane->SetResolution(32, 32);
  plane->Update();
  vtkNew<vtkPolyData> surface;
  surface->ShallowCopy(plane->GetOutput());
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    // N.L runs from -2e-4 to 2e-4 across the plane.
    const double across = surface->GetPoint(i)[0] / std::cos(angle);
    double n[3];
    for (int c = 0; c < 3; ++c)
    {
      n[c] = normal[c] + 2e-4 * across * toLight[c];
    }
    normals->SetTuple(i, n);
  }
  surface->GetPointData()->SetNormals(normals);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  const auto [samples, positional] = GetParam();
  window->SetMultiSamples(samples);
  window->SetSize(320, 240);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.2, 0.3);
  window->AddRenderer(renderer);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.78, 0.62);
  actor->GetProperty()->SetAmbient(0.1);
  actor->GetProperty()->SetSpecular(0.5);
  actor->GetProperty()->SetSpecularPower(1.0);
  renderer->AddActor(actor);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(toLight);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  if (positional)
  {
    light->PositionalOn();
    light->SetConeAngle(180.0);
    light->SetPosition(4.0 * toLight[0], 4.0 * toLight[1], 4.0 * toLight[2]);
  }
  renderer->AddLight(light);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 4.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCameraClippingRange();

  window->Render();
  const std::vector<unsigned char> native = GrabRGB(window);
  const long vtkCovered = tableshade::test::CoveredPixels(renderer);
  vtkNew<vtkTableShadingPass> pass;
  pass->SetSpecularModelToAsVTK();
  renderer->SetPass(pass);
  window->Render();
  const std::vector<unsigned char> table = GrabRGB(window);
  const Agreement agreement = CompareImages(table, native, Background);
  const char* folder = std::getenv("TABLESHADE_FIDELITY_IMAGES");
  if (folder != nullptr && *folder != '\0')
  {
    const std::string name = std::string(folder) + "/TerminatorStep" +
      (positional ? "Positional" : "Directional") + "Msaa" + std::to_string(samples);
    WritePng(native, window->GetSize(), name + "_vtk.png");
    WritePng(table, window->GetSize(), name + "_pass.png");
  }
  std::printf(
    "terminator step, %s light, %d samples: max %d/255, %.3f%% of %ld covered pixels within "
    "1/255\n",
    positional ? "positional" : "directional", pass->GetLastMultisamples(), agreement.maxDifference,
    agreement.shareWithin1, agreement.compared);
  EXPECT_TRUE(WithinSpec(agreement, 20000));
  EXPECT_TRUE(tableshade::test::ShadedWhatVtkCovered(pass, vtkCovered));
}

INSTANTIATE_TEST_SUITE_P(Lights, TerminatorStep,
  ::testing::Combine(::testing::Values(0, 4), ::testing::Bool()),
  [](const ::testing::TestParamInfo<std::tuple<int, bool>>& info)
  {
    return std::string(std::get<1>(info.param) ? "Positional" : "Directional") + "Msaa" +
      std::to_string(std::get<0>(info.param));
  });

} // namespace
