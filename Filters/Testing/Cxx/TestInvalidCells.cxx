// Cells with point ids out of range (>= the number of points, 2^60), negative ids, polygons of 1
// and 2 points and a strip of 2 points, mixed with good triangles: every filter of the project
// (smoothing with each preset, curvatures, reflection lines, displacement) must say so in
// exactly one warning with the right counts and the first cells named, drop them from its
// output (with their cell data), process the good cells exactly as the same mesh without the
// bad ones, and leave its input as it was.
#include "PolySmoothTestUtilities.h"
#include "vtkMeshCurvatures.h"
#include "vtkPolynomialSmoothingFilter.h"
#include "vtkReflectionLinesFilter.h"
#include "vtkVertexDisplacementFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkStringOutputWindow.h"

#include <sstream>

using namespace polysmooth_test;

namespace
{
// Every warning and error an algorithm emits, one string each.
struct Messages
{
  std::vector<std::string> Warnings;
  std::vector<std::string> Errors;
  vtkNew<vtkCallbackCommand> Command;

  explicit Messages(vtkObject* object)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long event, void* self, void* data) {
      auto* messages = static_cast<Messages*>(self);
      const std::string text = data ? static_cast<const char*>(data) : "";
      (event == vtkCommand::WarningEvent ? messages->Warnings : messages->Errors).push_back(text);
    });
    object->AddObserver(vtkCommand::WarningEvent, this->Command);
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
  // The warnings that mention invalid cells.
  std::vector<std::string> Invalid() const
  {
    std::vector<std::string> found;
    for (const std::string& w : this->Warnings)
    {
      if (w.find("invalid cell") != std::string::npos)
      {
        found.push_back(w);
      }
    }
    return found;
  }
};

// The test meshes: the same points, the clean one with the good cells only, the bad one with
// the bad cells among them; "CellTag" follows the good cells.
struct Meshes
{
  vtkSmartPointer<vtkPolyData> Clean;
  vtkSmartPointer<vtkPolyData> Bad;
  std::string Expected; // the warning's text after the class prefix
  vtkIdType Invalid = 0;
};

Meshes MakeMeshes()
{
  const int n = 13;
  const double h = 1.0 / (n - 1);
  auto surface = MakeHeightField(
    n, n, h, [](double x, double y) { return 0.3 * std::sin(3.0 * x) * std::cos(2.0 * y); });
  auto noisy = AddNoise(surface, 0.1 * h, 7, [](const double*) {
    return std::array<double, 3>{ 0.0, 0.0, 1.0 };
  });
  const vtkIdType numPoints = noisy->GetNumberOfPoints();
  vtkCellArray* good = noisy->GetPolys();

  Meshes m;
  m.Clean = vtkSmartPointer<vtkPolyData>::New();
  m.Bad = vtkSmartPointer<vtkPolyData>::New();
  m.Clean->SetPoints(noisy->GetPoints());
  m.Bad->SetPoints(noisy->GetPoints());
  vtkNew<vtkCellArray> cleanVerts, cleanPolys, badVerts, badLines, badPolys, badStrips;
  vtkNew<vtkIntArray> cleanTags, badTags;
  cleanTags->SetName("CellTag");
  badTags->SetName("CellTag");
  vtkNew<vtkDoubleArray> scalars; // a point array that must pass through
  scalars->SetName("Height");
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    scalars->InsertNextValue(noisy->GetPoint(p)[2]);
  }
  m.Clean->GetPointData()->AddArray(scalars);
  m.Bad->GetPointData()->AddArray(scalars);

  // Cell ids run verts, lines, polygons, strips.
  const vtkIdType zero = 0, outside = numPoints;
  cleanVerts->InsertNextCell(1, &zero);
  cleanTags->InsertNextValue(1000);
  badVerts->InsertNextCell(1, &zero); // cell 0
  badTags->InsertNextValue(1000);
  badVerts->InsertNextCell(1, &outside); // cell 1: out of range
  badTags->InsertNextValue(-1);
  const vtkIdType line[2] = { 5, -3 }; // cell 2: negative
  badLines->InsertNextCell(2, line);
  badTags->InsertNextValue(-1);

  const vtkIdType outOfRange[3] = { 0, 1, numPoints + 5 };
  const vtkIdType negative[3] = { -1, 1, 2 };
  const vtkIdType huge[3] = { vtkIdType(1) << 60, 3, 4 };
  const vtkIdType one[1] = { 7 };
  const vtkIdType two[2] = { 8, 9 };
  struct BadCell
  {
    vtkIdType Size;
    const vtkIdType* Ids;
  };
  const BadCell bad[5] = { { 3, outOfRange }, { 3, negative }, { 3, huge }, { 1, one },
    { 2, two } };
  vtkIdType badCellIds[5];
  vtkIdType cellId = 3;
  int nextBad = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < good->GetNumberOfCells(); ++c)
  {
    good->GetCellAtId(c, ids);
    cleanPolys->InsertNextCell(ids);
    cleanTags->InsertNextValue(static_cast<int>(1001 + c));
    badPolys->InsertNextCell(ids);
    badTags->InsertNextValue(static_cast<int>(1001 + c));
    ++cellId;
    if (c % 7 == 0 && nextBad < 5)
    {
      badPolys->InsertNextCell(bad[nextBad].Size, bad[nextBad].Ids);
      badTags->InsertNextValue(-1);
      badCellIds[nextBad++] = cellId++;
    }
  }
  const vtkIdType strip[2] = { 10, 11 };
  badStrips->InsertNextCell(2, strip);
  const vtkIdType stripId = cellId;
  badTags->InsertNextValue(-1);

  m.Clean->SetVerts(cleanVerts);
  m.Clean->SetPolys(cleanPolys);
  m.Clean->GetCellData()->AddArray(cleanTags);
  m.Bad->SetVerts(badVerts);
  m.Bad->SetLines(badLines);
  m.Bad->SetPolys(badPolys);
  m.Bad->SetStrips(badStrips);
  m.Bad->GetCellData()->AddArray(badTags);
  m.Invalid = 8;
  std::ostringstream text;
  text << "8 invalid cells were dropped (" << m.Clean->GetNumberOfCells()
       << " kept): 3 with a point id out of range (cell 1: id " << numPoints << ", cell "
       << badCellIds[0] << ": id " << numPoints + 5 << ", cell " << badCellIds[2]
       << ": id 1152921504606846976; there are " << numPoints
       << " points), 2 with a negative point id (cell 2: id -3, cell " << badCellIds[1]
       << ": id -1), 3 polygons or strips of fewer than 3 points (cell " << badCellIds[3]
       << ": 1 point, cell " << badCellIds[4] << ": 2 points, cell " << stripId << ": 2 points).";
  m.Expected = text.str();
  return m;
}

// Every cell's ids in range, polygons and strips of 3 points or more: checked here, not with
// the library's own helper.
bool OnlyValidCells(vtkPolyData* mesh)
{
  vtkCellArray* arrays[4] = { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(),
    mesh->GetStrips() };
  vtkNew<vtkIdList> ids;
  for (int a = 0; a < 4; ++a)
  {
    for (vtkIdType c = 0; c < arrays[a]->GetNumberOfCells(); ++c)
    {
      arrays[a]->GetCellAtId(c, ids);
      if (a >= 2 && ids->GetNumberOfIds() < 3)
      {
        return false;
      }
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        if (ids->GetId(k) < 0 || ids->GetId(k) >= mesh->GetNumberOfPoints())
        {
          return false;
        }
      }
    }
  }
  return true;
}

bool SameCells(vtkCellArray* a, vtkCellArray* b)
{
  if (a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return false;
  }
  vtkNew<vtkIdList> x, y;
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    a->GetCellAtId(c, x);
    b->GetCellAtId(c, y);
    if (x->GetNumberOfIds() != y->GetNumberOfIds() ||
      !std::equal(x->begin(), x->end(), y->begin()))
    {
      return false;
    }
  }
  return true;
}

// Arrays of the same names with the same values to @p tolerance (NaN matches NaN).
bool SameArrays(vtkFieldData* a, vtkFieldData* b, double tolerance, std::string& why,
  const char* skip = nullptr)
{
  for (int k = 0; k < a->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = vtkDataArray::SafeDownCast(a->GetAbstractArray(k));
    if (!x || (skip && x->GetName() && std::strcmp(x->GetName(), skip) == 0))
    {
      continue;
    }
    vtkDataArray* y = b->GetArray(x->GetName());
    if (!y || y->GetNumberOfTuples() != x->GetNumberOfTuples() ||
      y->GetNumberOfComponents() != x->GetNumberOfComponents())
    {
      why = std::string("array ") + (x->GetName() ? x->GetName() : "") + " differs in shape";
      return false;
    }
    for (vtkIdType t = 0; t < x->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
      {
        const double u = x->GetComponent(t, c), v = y->GetComponent(t, c);
        if (!(std::abs(u - v) <= tolerance || (std::isnan(u) && std::isnan(v))))
        {
          why = std::string("array ") + x->GetName() + " differs at tuple " + std::to_string(t);
          return false;
        }
      }
    }
  }
  return a->GetNumberOfArrays() - (skip && a->GetArray(skip) ? 1 : 0) ==
    b->GetNumberOfArrays() - (skip && b->GetArray(skip) ? 1 : 0);
}

// The output of the bad mesh against that of the clean one.
void Compare(Checker& check, const std::string& what, vtkPolyData* bad, vtkPolyData* clean,
  const char* skipField = nullptr)
{
  check.Expect(OnlyValidCells(bad), what + ": the output has only valid cells");
  check.Expect(bad->GetNumberOfPoints() == clean->GetNumberOfPoints() &&
      MaxPointDistance(bad, clean) <= 1e-12,
    what + ": the points are those of the mesh without the bad cells");
  check.Expect(SameCells(bad->GetVerts(), clean->GetVerts()) &&
      SameCells(bad->GetLines(), clean->GetLines()) &&
      SameCells(bad->GetPolys(), clean->GetPolys()) &&
      SameCells(bad->GetStrips(), clean->GetStrips()),
    what + ": the cells are those of the mesh without the bad cells");
  std::string why;
  check.Expect(SameArrays(bad->GetPointData(), clean->GetPointData(), 1e-12, why),
    what + ": point data: " + why);
  check.Expect(SameArrays(bad->GetCellData(), clean->GetCellData(), 0.0, why),
    what + ": cell data (CellTag follows the kept cells): " + why);
  check.Expect(SameArrays(bad->GetFieldData(), clean->GetFieldData(), 1e-12, why, skipField),
    what + ": field data: " + why);
}

// One warning about invalid cells, with the expected text, on top of the clean run's.
void ExpectOneWarning(Checker& check, const std::string& what, const Messages& bad,
  const Messages& clean, const std::string& expected, size_t invalidWarnings = 1)
{
  const std::vector<std::string> invalid = bad.Invalid();
  check.Expect(invalid.size() == invalidWarnings,
    what + ": " + std::to_string(invalidWarnings) + " warning(s) about invalid cells expected, got " +
      std::to_string(invalid.size()));
  check.Expect(bad.Warnings.size() == clean.Warnings.size() + invalidWarnings,
    what + ": the other warnings are the clean run's (" + std::to_string(bad.Warnings.size()) +
      " against " + std::to_string(clean.Warnings.size()) + ")");
  for (const std::string& w : invalid)
  {
    check.Expect(w.find(expected) != std::string::npos,
      what + ": the warning\n  " + w + "\nshould contain\n  " + expected);
  }
  check.Expect(bad.Errors.empty() && clean.Errors.empty(), what + ": no error");
}

// A filter of one input on the bad and on the clean mesh, configured alike; @p more checks
// what is particular to the filter.
template <typename Filter, typename Configure, typename More>
void CheckFilter(
  Checker& check, const Meshes& m, const std::string& what, Configure configure, More more)
{
  vtkNew<Filter> bad, clean;
  Messages badMessages(bad), cleanMessages(clean);
  configure(bad.GetPointer());
  configure(clean.GetPointer());
  bad->SetInputData(m.Bad);
  clean->SetInputData(m.Clean);
  bad->Update();
  clean->Update();
  ExpectOneWarning(check, what, badMessages, cleanMessages, m.Expected);
  check.Expect(bad->GetNumberOfInvalidCells() == m.Invalid && clean->GetNumberOfInvalidCells() == 0,
    what + ": GetNumberOfInvalidCells()");
  more(bad.GetPointer(), clean.GetPointer());
}

template <typename Configure>
void CheckSmoothing(Checker& check, const Meshes& m, const std::string& what, Configure configure)
{
  CheckFilter<vtkPolynomialSmoothingFilter>(check, m, what, configure,
    [&](vtkPolynomialSmoothingFilter* bad, vtkPolynomialSmoothingFilter* clean) {
      vtkDataArray* field = bad->GetOutput()->GetFieldData()->GetArray("NumberOfInvalidCells");
      check.Expect(
        field && field->GetTuple1(0) == m.Invalid, what + ": field data NumberOfInvalidCells");
      Compare(check, what, bad->GetOutput(), clean->GetOutput(), "NumberOfInvalidCells");
      check.Expect(bad->GetNumberOfIterationsRun() == clean->GetNumberOfIterationsRun() &&
          bad->GetNumberOfIterationsRun() > 0,
        what + ": the same iterations run");
      check.Expect(
        MaxPointDistance(bad->GetOutput(), m.Bad) > 1e-6, what + ": the mesh was smoothed");
    });
}
} // namespace

int TestInvalidCells(int, char*[])
{
  Checker check("TestInvalidCells");
  // Warnings nobody observes, such as those of a filter run inside another (the Auto preset's
  // sharp branch), end up here: none may be about invalid cells.
  vtkNew<vtkStringOutputWindow> window;
  vtkSmartPointer<vtkOutputWindow> previousWindow = vtkOutputWindow::GetInstance();
  vtkOutputWindow::SetInstance(window);
  Meshes m = MakeMeshes();
  vtkNew<vtkPolyData> before;
  before->DeepCopy(m.Bad);
  const vtkMTimeType mtime = m.Bad->GetMTime();

  CheckSmoothing(check, m, "Paper", [](vtkPolynomialSmoothingFilter* f) { f->SetPresetToPaper(); });
  CheckSmoothing(check, m, "Robust", [](vtkPolynomialSmoothingFilter* f) { f->SetPresetToRobust(); });
  CheckSmoothing(check, m, "Auto", [](vtkPolynomialSmoothingFilter* f) { f->SetPresetToAuto(); });
  CheckSmoothing(check, m, "Paper, Gauss-Seidel, boundary", [](vtkPolynomialSmoothingFilter* f) {
    f->SetUpdateSchemeToGaussSeidel();
    f->BoundarySmoothingOn();
    f->SetErosionAngle(30.0);
  });

  const auto compare = [&](const std::string& what) {
    return [&check, what](vtkPolyDataAlgorithm* bad, vtkPolyDataAlgorithm* clean) {
      Compare(check, what, bad->GetOutput(), clean->GetOutput());
    };
  };
  for (int method : { vtkMeshCurvatures::FITTED, vtkMeshCurvatures::ONE_RING })
  {
    const std::string what =
      std::string("curvatures ") + (method == vtkMeshCurvatures::FITTED ? "FITTED" : "ONE_RING");
    CheckFilter<vtkMeshCurvatures>(check, m, what,
      [method](vtkMeshCurvatures* f) { f->SetMethod(method); }, compare(what));
  }
  for (int source :
    { vtkReflectionLinesFilter::MESH_NORMALS, vtkReflectionLinesFilter::FITTED_NORMALS })
  {
    const std::string what = std::string("reflection lines ") +
      (source == vtkReflectionLinesFilter::MESH_NORMALS ? "MESH_NORMALS" : "FITTED_NORMALS");
    CheckFilter<vtkReflectionLinesFilter>(check, m, what,
      [source](vtkReflectionLinesFilter* f) { f->SetNormalSource(source); }, compare(what));
  }

  // Displacement: the bad mesh as the reference, as the deformed mesh, or both.
  vtkNew<vtkPolynomialSmoothingFilter> smoother;
  smoother->SetInputData(m.Clean);
  smoother->Update();
  vtkNew<vtkPolyData> smoothed;
  smoothed->ShallowCopy(smoother->GetOutput());
  smoothed->GetPointData()->Initialize();
  smoothed->GetFieldData()->Initialize();
  for (int mode : { vtkVertexDisplacementFilter::SAME_TOPOLOGY,
         vtkVertexDisplacementFilter::CLOSEST_POINT })
  {
    for (int which = 0; which < 3; ++which) // 0: bad reference, 1: bad deformed, 2: both
    {
      const std::string what = std::string("displacement ") +
        (mode == vtkVertexDisplacementFilter::SAME_TOPOLOGY ? "SAME_TOPOLOGY" : "CLOSEST_POINT") +
        (which == 0 ? ", bad reference" : (which == 1 ? ", bad deformed" : ", both bad"));
      vtkPolyData* deformedClean = which == 0 ? smoothed.GetPointer() : m.Clean.GetPointer();
      vtkPolyData* deformedBad = which == 0 ? smoothed.GetPointer() : m.Bad.GetPointer();
      vtkPolyData* referenceClean = which == 1 ? smoothed.GetPointer() : m.Clean.GetPointer();
      vtkPolyData* referenceBad = which == 1 ? smoothed.GetPointer() : m.Bad.GetPointer();
      vtkNew<vtkVertexDisplacementFilter> bad, clean;
      Messages badMessages(bad), cleanMessages(clean);
      bad->SetMode(mode);
      clean->SetMode(mode);
      bad->SetReferenceData(referenceBad);
      bad->SetDeformedData(deformedBad);
      clean->SetReferenceData(referenceClean);
      clean->SetDeformedData(deformedClean);
      bad->Update();
      clean->Update();
      ExpectOneWarning(check, what, badMessages, cleanMessages, m.Expected, which == 2 ? 2 : 1);
      const char* whose = which == 1 ? "The deformed surface: " : "The reference surface: ";
      check.Expect(!badMessages.Invalid().empty() &&
          badMessages.Invalid()[0].find(whose) != std::string::npos,
        what + ": the warning says which input");
      check.Expect(bad->GetNumberOfInvalidCells() == (which == 2 ? 2 : 1) * m.Invalid,
        what + ": GetNumberOfInvalidCells()");
      check.Near(bad->GetMeanDisplacement(), clean->GetMeanDisplacement(), 1e-12, what + ": mean");
      check.Near(bad->GetMaxDisplacement(), clean->GetMaxDisplacement(), 1e-12, what + ": max");
      Compare(check, what, bad->GetOutput(), clean->GetOutput());
    }
  }

  // Only bad cells: nothing to smooth, an output without cells, the points as they were.
  {
    vtkNew<vtkPolyData> only;
    only->SetPoints(m.Bad->GetPoints());
    vtkNew<vtkCellArray> polys;
    const vtkIdType a[3] = { 0, 1, -7 }, b[2] = { 0, 1 };
    polys->InsertNextCell(3, a);
    polys->InsertNextCell(2, b);
    only->SetPolys(polys);
    vtkNew<vtkPolynomialSmoothingFilter> filter;
    Messages messages(filter);
    filter->SetInputData(only);
    filter->Update();
    check.Expect(messages.Invalid().size() == 1 && filter->GetNumberOfInvalidCells() == 2,
      "only bad cells: one warning, 2 invalid cells");
    check.Expect(filter->GetOutput()->GetNumberOfCells() == 0 &&
        MaxPointDistance(filter->GetOutput(), only) == 0.0,
      "only bad cells: no cells, points passed through");
  }

  vtkOutputWindow::SetInstance(previousWindow);
  const std::string unobserved = window->GetOutput();
  check.Expect(unobserved.find("invalid cell") == std::string::npos,
    "no unobserved warning about invalid cells (a filter run inside another validated again):\n" +
      unobserved);

  // The input is as it was: points, cells, cell data, modification time.
  check.Expect(m.Bad->GetMTime() == mtime, "the input's MTime is unchanged");
  check.Expect(BitIdentical(m.Bad, before) && SameCells(m.Bad->GetVerts(), before->GetVerts()) &&
      SameCells(m.Bad->GetLines(), before->GetLines()) &&
      SameCells(m.Bad->GetPolys(), before->GetPolys()) &&
      SameCells(m.Bad->GetStrips(), before->GetStrips()) &&
      m.Bad->GetCellData()->GetArray("CellTag")->GetNumberOfTuples() == before->GetNumberOfCells(),
    "the input is unchanged");
  return check.Result();
}
