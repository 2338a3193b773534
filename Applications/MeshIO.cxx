#include "MeshIO.h"

#include "Console.h"
#include "MeshReaders.h"
#include "OutputFile.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellTypes.h"
#include "vtkDataSet.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkGeometryFilter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkTriangle.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#ifdef POLYSMOOTH_HAS_EXPAT_FIX
#include "polysmooth_expat_fix.h"
#endif

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

namespace polysmooth_cli
{
namespace
{

std::string Quote(const std::string& path)
{
  return "'" + path + "'";
}

const char* FormatName(MeshFormat format)
{
  switch (format)
  {
    case MeshFormat::PLY:
      return "PLY";
    case MeshFormat::STL:
      return "STL";
    case MeshFormat::OBJ:
      return "OBJ";
    case MeshFormat::VTP:
      return "VTK XML PolyData";
    case MeshFormat::LegacyVTK:
      return "legacy VTK";
    default:
      return "unknown";
  }
}

// Checks what the file system can tell before a reader is involved.
bool CheckReadableFile(const std::string& path, std::string& error)
{
  namespace fs = std::filesystem;
  std::error_code code;
  const fs::file_status status = fs::status(path, code);
  if (!fs::exists(status))
  {
    error = Quote(path) + " does not exist";
    return false;
  }
  if (fs::is_directory(status))
  {
    error = Quote(path) + " is a directory, not a mesh file";
    return false;
  }
  if (!fs::is_regular_file(status))
  {
    // A FIFO or a device would block the reader or never end.
    error = Quote(path) + " is not a regular file (a FIFO, socket or device), not a mesh file";
    return false;
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream)
  {
    error = Quote(path) + " cannot be opened: " + std::strerror(errno);
    return false;
  }
  if (stream.peek() == std::ifstream::traits_type::eof())
  {
    error = Quote(path) + " is empty";
    return false;
  }
  return true;
}

// Runs a reader, turning the errors VTK reports into @p error; its warnings too, as they mean
// lost data (fewer values than declared, say).
bool RunReader(vtkAlgorithm* reader, const std::string& path, MeshFormat format, std::string& error)
{
  Console::Get().BeginCapture(true);
  // Should VTK's reader crash all the same, the crash line names the file.
  SetCrashMessage(std::string("while VTK's ") + FormatName(format) + " reader read " + Quote(path));
  reader->Update();
  ClearCrashMessage();
  const std::string messages = Console::Get().EndCapture();
  if (!messages.empty() || reader->GetErrorCode() != 0)
  {
    error = "cannot read " + Quote(path) + " as " + FormatName(format) + ": " +
      (messages.empty() ? "the reader failed" : messages);
    if (messages.find("Error parsing XML") != std::string::npos && !ReadsAppendedXML())
    {
      error += " (" + XMLReadingNote() + ")";
    }
    return false;
  }
  return true;
}

// A dataset that is not polydata is accepted when it is made of polygons only; volume cells
// or no polygons at all mean it is not a surface.
vtkSmartPointer<vtkPolyData> SurfaceOfDataSet(
  vtkDataSet* data, const std::string& path, std::string& error)
{
  std::map<int, vtkIdType> volumeCells;
  vtkIdType surfaceCells = 0;
  // Structured datasets have one cell type: the first cell tells (a 10^9-voxel image declared
  // in a few bytes is refused at once, not after a billion lookups).
  const bool structured = data->IsA("vtkImageData") || data->IsA("vtkRectilinearGrid") ||
    data->IsA("vtkStructuredGrid");
  const vtkIdType cellCount = data->GetNumberOfCells();
  for (vtkIdType c = 0; c < (structured ? std::min<vtkIdType>(cellCount, 1) : cellCount); ++c)
  {
    const vtkIdType count = structured ? cellCount : 1;
    const int type = data->GetCellType(c);
    const int dimension = vtkCellTypes::GetDimension(static_cast<unsigned char>(type));
    if (dimension == 3)
    {
      volumeCells[type] += count;
    }
    else if (dimension == 2)
    {
      surfaceCells += count;
    }
  }
  if (!volumeCells.empty())
  {
    std::ostringstream cells;
    for (const auto& entry : volumeCells)
    {
      cells << (cells.tellp() > 0 ? ", " : "") << entry.second << ' '
            << vtkCellTypes::GetClassNameFromTypeId(entry.first);
    }
    error = Quote(path) + " is not a surface: it is a " + data->GetClassName() +
      " with volume cells (" + cells.str() +
      "); extract its boundary surface first (vtkGeometryFilter, ParaView's Extract Surface)";
    return nullptr;
  }
  if (cellCount == 0)
  {
    error = Quote(path) + " is not a surface: its " + data->GetClassName() + " has " +
      std::to_string(data->GetNumberOfPoints()) + " points and no cells";
    return nullptr;
  }
  if (surfaceCells == 0)
  {
    error = Quote(path) + " is not a surface: its " + data->GetClassName() + " has " +
      std::to_string(data->GetNumberOfCells()) + " cells and none of them is a polygon";
    return nullptr;
  }
  vtkNew<vtkGeometryFilter> surface;
  surface->MergingOff(); // keeps the input points, in order
  surface->SetInputData(data);
  surface->Update();
  return surface->GetOutput();
}

bool CheckSurface(vtkPolyData* mesh, const std::string& path, std::string& error)
{
  if (mesh->GetNumberOfPoints() == 0)
  {
    error = Quote(path) + " contains no points";
    return false;
  }
  if (mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
  {
    error = Quote(path) + " is not a surface: it has no polygons or triangle strips (" +
      std::to_string(mesh->GetNumberOfLines()) + " lines, " +
      std::to_string(mesh->GetNumberOfVerts()) + " vertex cells, " +
      std::to_string(mesh->GetNumberOfPoints()) + " points)";
    return false;
  }
  return true;
}

}

bool ReadsAppendedXML()
{
#ifdef POLYSMOOTH_HAS_EXPAT_FIX
  return polysmooth_expat_fix_active() != 0;
#else
  return true; // PolySmoothExpatFix is built wherever expat defers reparsing
#endif
}

std::string XMLReadingNote()
{
#ifdef POLYSMOOTH_HAS_EXPAT_FIX
  return ReadsAppendedXML()
    ? "XML appended data: readable (PolySmoothExpatFix turns expat's reparse deferral off)"
    : "XML appended data: NOT readable, PolySmoothExpatFix is not in front of expat; "
      "set LD_PRELOAD to its libPolySmoothExpatFix.so";
#else
  return "XML appended data: readable (expat does not defer reparsing)";
#endif
}

MeshFormat FormatOfPath(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::map<std::string, MeshFormat> formats = { { ".ply", MeshFormat::PLY },
    { ".stl", MeshFormat::STL }, { ".obj", MeshFormat::OBJ }, { ".vtp", MeshFormat::VTP },
    { ".vtk", MeshFormat::LegacyVTK } };
  const auto found = formats.find(extension);
  return found == formats.end() ? MeshFormat::Unknown : found->second;
}

const char* KnownExtensions()
{
  return ".ply, .stl, .obj, .vtp or .vtk";
}

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path, std::string& error)
{
  const MeshFormat format = FormatOfPath(path);
  if (format == MeshFormat::Unknown)
  {
    error = Quote(path) + " has an unknown extension: polysmooth reads " +
      std::string(KnownExtensions()) + " files";
    return nullptr;
  }
  if (!CheckReadableFile(path, error))
  {
    return nullptr;
  }

  const std::string cannot = "cannot read " + Quote(path) + " as " + FormatName(format) + ": ";
  vtkSmartPointer<vtkPolyData> mesh;
  std::string problem;
  switch (format)
  {
    case MeshFormat::PLY:
    case MeshFormat::STL:
    case MeshFormat::OBJ:
      // polysmooth's own readers: VTK 9.2's crash or allocate without bound on bad files.
      mesh = format == MeshFormat::PLY ? ReadPLYFile(path, problem)
        : format == MeshFormat::STL    ? ReadSTLFile(path, problem)
                                       : ReadOBJFile(path, problem);
      if (!mesh)
      {
        error = cannot + problem;
        return nullptr;
      }
      break;
    case MeshFormat::VTP:
    {
      if (!PrecheckVTP(path, problem))
      {
        error = cannot + problem;
        return nullptr;
      }
      vtkNew<vtkXMLPolyDataReader> reader;
      reader->SetFileName(path.c_str());
      if (!RunReader(reader, path, format, error))
      {
        return nullptr;
      }
      mesh = reader->GetOutput();
      if (!ValidateDataSet(mesh, problem))
      {
        error = cannot + problem;
        return nullptr;
      }
      break;
    }
    case MeshFormat::LegacyVTK:
    {
      if (!PrecheckLegacyVTK(path, problem))
      {
        error = cannot + problem;
        return nullptr;
      }
      vtkNew<vtkGenericDataObjectReader> reader;
      reader->SetFileName(path.c_str());
      reader->ReadAllScalarsOn();
      reader->ReadAllVectorsOn();
      reader->ReadAllNormalsOn();
      reader->ReadAllTensorsOn();
      reader->ReadAllColorScalarsOn();
      reader->ReadAllTCoordsOn();
      reader->ReadAllFieldsOn();
      if (!RunReader(reader, path, format, error))
      {
        return nullptr;
      }
      vtkDataObject* data = reader->GetOutput();
      auto* dataSet = vtkDataSet::SafeDownCast(data);
      if (dataSet && !ValidateDataSet(dataSet, problem))
      {
        error = cannot + problem;
        return nullptr;
      }
      if (auto* polyData = vtkPolyData::SafeDownCast(data))
      {
        mesh = polyData;
      }
      else if (dataSet)
      {
        mesh = SurfaceOfDataSet(dataSet, path, error);
        if (!mesh)
        {
          return nullptr;
        }
      }
      else
      {
        error = Quote(path) + " is not a surface: it holds " +
          (data ? std::string("a ") + data->GetClassName() : std::string("no dataset"));
        return nullptr;
      }
      break;
    }
    default:
      break;
  }
  if (!mesh || !CheckSurface(mesh, path, error))
  {
    return nullptr;
  }
  return mesh;
}

namespace
{

// The shortest text that reads back as the same value of the points' type.
template <typename T>
void AppendNumber(std::string& text, T value)
{
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  text.append(buffer, result.ptr);
}

void AppendNumber(std::string& text, vtkIdType value)
{
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  text.append(buffer, result.ptr);
}

template <typename T>
void AppendLittleEndian(std::string& bytes, T value)
{
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  const std::uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  if (first != 1) // a big-endian host
  {
    std::reverse(raw, raw + sizeof(T));
  }
  bytes.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

// The polygons, and the strips as triangles (every other one turned around to keep the
// orientation), each as a list of point ids.
void ForEachFace(vtkPolyData* mesh, const std::function<void(const vtkIdType*, vtkIdType)>& face)
{
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  auto polys = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    polys->GetCurrentCell(size, ids);
    face(ids, size);
  }
  auto strips = vtk::TakeSmartPointer(mesh->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    strips->GetCurrentCell(size, ids);
    for (vtkIdType i = 0; i + 2 < size; ++i)
    {
      const vtkIdType triangle[3] = { ids[i], ids[i + 1 + (i % 2)], ids[i + 2 - (i % 2)] };
      face(triangle, 3);
    }
  }
}

// OBJ: "v x y z" with the digits that give back the points exactly (float or double), then
// "f" lines (1-based) for the polygons and the triangles of the strips.
void SerializeOBJ(vtkPolyData* mesh, std::string& text)
{
  text = "# polysmooth\n";
  vtkPoints* points = mesh->GetPoints();
  const bool single = points && points->GetDataType() == VTK_FLOAT;
  const vtkIdType count = points ? points->GetNumberOfPoints() : 0;
  text.reserve(
    static_cast<size_t>(count) * 40 + static_cast<size_t>(mesh->GetNumberOfPolys()) * 24);
  for (vtkIdType p = 0; p < count; ++p)
  {
    double xyz[3];
    points->GetPoint(p, xyz);
    text += 'v';
    for (const double value : xyz)
    {
      text += ' ';
      if (single)
      {
        AppendNumber(text, static_cast<float>(value));
      }
      else
      {
        AppendNumber(text, value);
      }
    }
    text += '\n';
  }
  auto face = [&text](const vtkIdType* ids, vtkIdType size)
  {
    text += 'f';
    for (vtkIdType i = 0; i < size; ++i)
    {
      text += ' ';
      AppendNumber(text, static_cast<vtkIdType>(ids[i] + 1));
    }
    text += '\n';
  };
  ForEachFace(mesh, face);
}

// PLY: the points (float or double, as the mesh has them) and the faces, little-endian binary
// or text. VTK 9.2's vtkPLYWriter writes nothing to its output string, and its face counts are
// one byte: here they are an int when a face has more than 255 points.
void SerializePLY(vtkPolyData* mesh, bool ascii, std::string& bytes)
{
  vtkPoints* points = mesh->GetPoints();
  const bool single = !points || points->GetDataType() != VTK_DOUBLE;
  const vtkIdType count = points ? points->GetNumberOfPoints() : 0;
  vtkIdType faces = 0, largest = 0;
  ForEachFace(mesh,
    [&](const vtkIdType*, vtkIdType size)
    {
      ++faces;
      largest = std::max(largest, size);
    });
  const bool wideCounts = largest > 255;
  bytes = std::string("ply\nformat ") + (ascii ? "ascii" : "binary_little_endian") +
    " 1.0\ncomment written by polysmooth\nelement vertex " + std::to_string(count) + "\n";
  for (const char* axis : { "x", "y", "z" })
  {
    bytes += std::string("property ") + (single ? "float " : "double ") + axis + "\n";
  }
  bytes += "element face " + std::to_string(faces) + "\nproperty list " +
    (wideCounts ? "int" : "uchar") + " int vertex_indices\nend_header\n";
  bytes.reserve(bytes.size() + static_cast<size_t>(count) * (ascii ? 40 : 24) +
    static_cast<size_t>(faces) * (ascii ? 24 : 13));
  for (vtkIdType p = 0; p < count; ++p)
  {
    double xyz[3];
    points->GetPoint(p, xyz);
    for (int i = 0; i < 3; ++i)
    {
      if (ascii)
      {
        if (single)
        {
          AppendNumber(bytes, static_cast<float>(xyz[i]));
        }
        else
        {
          AppendNumber(bytes, xyz[i]);
        }
        bytes += i < 2 ? ' ' : '\n';
      }
      else if (single)
      {
        AppendLittleEndian(bytes, static_cast<float>(xyz[i]));
      }
      else
      {
        AppendLittleEndian(bytes, xyz[i]);
      }
    }
  }
  ForEachFace(mesh,
    [&](const vtkIdType* ids, vtkIdType size)
    {
      if (ascii)
      {
        AppendNumber(bytes, size);
        for (vtkIdType i = 0; i < size; ++i)
        {
          bytes += ' ';
          AppendNumber(bytes, ids[i]);
        }
        bytes += '\n';
        return;
      }
      if (wideCounts)
      {
        AppendLittleEndian(bytes, static_cast<std::int32_t>(size));
      }
      else
      {
        AppendLittleEndian(bytes, static_cast<std::uint8_t>(size));
      }
      for (vtkIdType i = 0; i < size; ++i)
      {
        AppendLittleEndian(bytes, static_cast<std::int32_t>(ids[i]));
      }
    });
}

// STL: the polygons and strips as triangles (vtkTriangleFilter), each with its unit normal.
void SerializeSTL(vtkPolyData* mesh, bool ascii, std::string& bytes)
{
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(mesh->GetPoints());
  surface->SetPolys(mesh->GetPolys());
  surface->SetStrips(mesh->GetStrips());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(surface);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  vtkPolyData* result = triangles->GetOutput();
  vtkPoints* points = result->GetPoints();
  const vtkIdType count = result->GetNumberOfPolys();
  if (ascii)
  {
    bytes = "solid polysmooth\n";
  }
  else
  {
    std::string header = "polysmooth binary STL";
    header.resize(80, ' ');
    bytes = header;
    AppendLittleEndian(bytes, static_cast<std::uint32_t>(count));
    bytes.reserve(84 + static_cast<size_t>(count) * 50);
  }
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  auto cells = vtk::TakeSmartPointer(result->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    cells->GetCurrentCell(size, ids);
    if (size != 3)
    {
      continue;
    }
    double corners[3][3];
    for (int c = 0; c < 3; ++c)
    {
      points->GetPoint(ids[c], corners[c]);
    }
    double normal[3];
    vtkTriangle::ComputeNormal(corners[0], corners[1], corners[2], normal);
    if (ascii)
    {
      bytes += " facet normal";
      for (const double value : normal)
      {
        bytes += ' ';
        AppendNumber(bytes, static_cast<float>(value));
      }
      bytes += "\n  outer loop\n";
      for (const auto& corner : corners)
      {
        bytes += "   vertex";
        for (const double value : corner)
        {
          bytes += ' ';
          AppendNumber(bytes, static_cast<float>(value));
        }
        bytes += '\n';
      }
      bytes += "  endloop\n endfacet\n";
    }
    else
    {
      for (const double value : normal)
      {
        AppendLittleEndian(bytes, static_cast<float>(value));
      }
      for (const auto& corner : corners)
      {
        for (const double value : corner)
        {
          AppendLittleEndian(bytes, static_cast<float>(value));
        }
      }
      AppendLittleEndian(bytes, static_cast<std::uint16_t>(0));
    }
  }
  if (ascii)
  {
    bytes += "endsolid polysmooth\n";
  }
}

// Runs a VTK writer that writes to a string, turning its messages into @p error.
bool RunWriter(const std::function<int()>& write, vtkAlgorithm* writer, std::string& error)
{
  Console::Get().BeginCapture();
  const int written = write();
  const std::string messages = Console::Get().EndCapture();
  if (!written || writer->GetErrorCode() != 0 || !messages.empty())
  {
    error = messages.empty() ? std::string("the writer failed") : messages;
    return false;
  }
  return true;
}

}

bool SerializeSurface(
  vtkPolyData* mesh, MeshFormat format, bool ascii, std::string& bytes, std::string& error)
{
  bytes.clear();
  switch (format)
  {
    case MeshFormat::PLY:
      SerializePLY(mesh, ascii, bytes);
      break;
    case MeshFormat::STL:
      SerializeSTL(mesh, ascii, bytes);
      break;
    case MeshFormat::OBJ:
      SerializeOBJ(mesh, bytes);
      break;
    case MeshFormat::VTP:
    {
      vtkNew<vtkXMLPolyDataWriter> vtp;
      // Inline rather than appended data: other VTK 9.1/9.2 programs (Debian 12's ParaView
      // among them) cannot read appended data through an expat that defers reparsing (2.6,
      // and Debian 12's security update of 2.5) unless they preload PolySmoothExpatFix.
      if (ascii)
      {
        vtp->SetDataModeToAscii();
      }
      else
      {
        vtp->SetDataModeToBinary();
      }
      vtp->WriteToOutputStringOn();
      vtp->SetInputData(mesh);
      if (!RunWriter([&vtp]() { return vtp->Write(); }, vtp, error))
      {
        return false;
      }
      bytes = vtp->GetOutputString();
      break;
    }
    case MeshFormat::LegacyVTK:
    {
      vtkNew<vtkPolyDataWriter> legacy;
      legacy->SetFileType(ascii ? VTK_ASCII : VTK_BINARY);
      legacy->SetFileVersion(vtkPolyDataWriter::VTK_LEGACY_READER_VERSION_4_2); // any VTK reads it
      legacy->WriteToOutputStringOn();
      legacy->SetInputData(mesh);
      if (!RunWriter([&legacy]() { return legacy->Write(); }, legacy, error))
      {
        return false;
      }
      bytes.assign(legacy->GetOutputString(), static_cast<size_t>(legacy->GetOutputStringLength()));
      break;
    }
    default:
      error = std::string("unknown format: polysmooth writes ") + KnownExtensions() + " files";
      return false;
  }
  if (bytes.empty())
  {
    error = "the writer produced nothing";
    return false;
  }
  return true;
}

bool WriteSurface(
  vtkPolyData* mesh, OutputFile& file, const std::string& path, bool ascii, std::string& error)
{
  std::string bytes;
  if (!SerializeSurface(mesh, FormatOfPath(path), ascii, bytes, error))
  {
    file.Discard();
    error = "cannot write " + Quote(path) + ": " + error;
    return false;
  }
  if (!file.IsOpen() && !file.Open(path, error))
  {
    return false;
  }
  return file.Write(bytes, error) && file.Commit(error);
}

bool WriteSurface(vtkPolyData* mesh, const std::string& path, bool ascii, std::string& error)
{
  OutputFile file;
  return WriteSurface(mesh, file, path, ascii, error);
}

}
