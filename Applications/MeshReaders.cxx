#include "MeshReaders.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellType.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataCompressor.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRectilinearGrid.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkLZ4DataCompressor.h"
#include "vtkLZMADataCompressor.h"
#include "vtkZLibDataCompressor.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace polysmooth_cli
{
namespace
{

// ---------------------------------------------------------------------------------------------
// Common

// At most @p length characters of @p text for a message, with anything not printable shown as
// '?' (a file's bytes never reach the terminal raw).
std::string Shown(std::string_view text, size_t length = 40)
{
  std::string shown;
  for (const char c : text.substr(0, length))
  {
    const auto u = static_cast<unsigned char>(c);
    shown += (u >= 0x20 && u < 0x7f) ? c : '?';
  }
  if (text.size() > length)
  {
    shown += "...";
  }
  return shown;
}

std::string Count(std::uint64_t value, const char* what)
{
  return std::to_string(value) + " " + what;
}

bool ReadBytes(const std::string& path, std::string& bytes, std::string& error)
{
  const int descriptor = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (descriptor < 0)
  {
    error = std::string("cannot open it: ") + std::strerror(errno);
    return false;
  }
  struct stat status;
  if (fstat(descriptor, &status) != 0 || !S_ISREG(status.st_mode))
  {
    close(descriptor);
    error = "it is not a regular file";
    return false;
  }
  bytes.clear();
  bytes.reserve(static_cast<size_t>(status.st_size));
  char buffer[1 << 16];
  while (true)
  {
    const ssize_t got = read(descriptor, buffer, sizeof(buffer));
    if (got < 0 && errno == EINTR)
    {
      continue;
    }
    if (got < 0)
    {
      error = std::string("cannot read it: ") + std::strerror(errno);
      close(descriptor);
      return false;
    }
    if (got == 0)
    {
      break;
    }
    bytes.append(buffer, static_cast<size_t>(got));
  }
  close(descriptor);
  return true;
}

bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// Whitespace-separated tokens of a text, with the line they start on.
class Tokens
{
public:
  Tokens(const char* data, size_t size, size_t position = 0)
    : Data(data)
    , Size(size)
    , Position(position)
  {
  }

  bool Next(std::string_view& token)
  {
    while (this->Position < this->Size && IsSpace(this->Data[this->Position]))
    {
      this->Position++;
    }
    if (this->Position >= this->Size)
    {
      return false;
    }
    const size_t start = this->Position;
    while (this->Position < this->Size && !IsSpace(this->Data[this->Position]))
    {
      this->Position++;
    }
    token = std::string_view(this->Data + start, this->Position - start);
    return true;
  }

  /// The rest of the current line (for names after "solid"), without the newline.
  std::string_view RestOfLine()
  {
    const size_t start = this->Position;
    while (this->Position < this->Size && this->Data[this->Position] != '\n')
    {
      this->Position++;
    }
    return std::string_view(this->Data + start, this->Position - start);
  }

  size_t Remaining() const { return this->Size - std::min(this->Position, this->Size); }

private:
  const char* Data;
  size_t Size;
  size_t Position;
};

bool ParseDouble(std::string_view token, double& value)
{
  if (!token.empty() && token[0] == '+')
  {
    token.remove_prefix(1);
  }
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  if (result.ec == std::errc::result_out_of_range)
  {
    // Beyond the doubles: strtod tells an overflow (infinite, reported as not finite) from an
    // underflow (0 or a denormal, as good as any value).
    value = std::strtod(std::string(token).c_str(), nullptr);
    return result.ptr == token.data() + token.size();
  }
  return result.ec == std::errc() && result.ptr == token.data() + token.size();
}

bool ParseInteger(std::string_view token, std::int64_t& value)
{
  if (!token.empty() && token[0] == '+')
  {
    token.remove_prefix(1);
  }
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  return result.ec == std::errc() && result.ptr == token.data() + token.size();
}

// A count in a header: a whole number from 0 to 2^62.
bool ParseCount(std::string_view token, std::uint64_t& value)
{
  std::int64_t parsed = 0;
  if (!ParseInteger(token, parsed) || parsed < 0 || parsed > (std::int64_t(1) << 62))
  {
    return false;
  }
  value = static_cast<std::uint64_t>(parsed);
  return true;
}

std::string LowerCase(std::string_view text)
{
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower;
}

// The polydata from points and polygons whose ids are known to be in range.
vtkSmartPointer<vtkPolyData> MakePolyData(vtkPoints* points,
  const std::vector<vtkIdType>& offsets, const std::vector<vtkIdType>& connectivity)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  vtkNew<vtkIdTypeArray> offsetArray;
  offsetArray->SetNumberOfValues(static_cast<vtkIdType>(offsets.size()));
  std::copy(offsets.begin(), offsets.end(), offsetArray->GetPointer(0));
  vtkNew<vtkIdTypeArray> connectivityArray;
  connectivityArray->SetNumberOfValues(static_cast<vtkIdType>(connectivity.size()));
  std::copy(connectivity.begin(), connectivity.end(), connectivityArray->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsetArray, connectivityArray);
  mesh->SetPolys(polys);
  return mesh;
}

// ---------------------------------------------------------------------------------------------
// PLY

enum class PlyType
{
  Invalid,
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

PlyType PlyTypeOf(std::string_view name)
{
  static const std::pair<const char*, PlyType> names[] = { { "char", PlyType::Int8 },
    { "int8", PlyType::Int8 }, { "uchar", PlyType::UInt8 }, { "uint8", PlyType::UInt8 },
    { "short", PlyType::Int16 }, { "int16", PlyType::Int16 }, { "ushort", PlyType::UInt16 },
    { "uint16", PlyType::UInt16 }, { "int", PlyType::Int32 }, { "int32", PlyType::Int32 },
    { "uint", PlyType::UInt32 }, { "uint32", PlyType::UInt32 }, { "float", PlyType::Float32 },
    { "float32", PlyType::Float32 }, { "double", PlyType::Float64 },
    { "float64", PlyType::Float64 } };
  for (const auto& entry : names)
  {
    if (name == entry.first)
    {
      return entry.second;
    }
  }
  return PlyType::Invalid;
}

size_t PlySize(PlyType type)
{
  switch (type)
  {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
    default:
      return 0;
  }
}

bool IsPlyInteger(PlyType type)
{
  return type != PlyType::Float32 && type != PlyType::Float64;
}

struct PlyProperty
{
  std::string Name;
  bool IsList = false;
  PlyType CountType = PlyType::Invalid;
  PlyType Type = PlyType::Invalid;
};

struct PlyElement
{
  std::string Name;
  std::uint64_t Count = 0;
  std::vector<PlyProperty> Properties;
};

enum class PlyFormat
{
  ASCII,
  LittleEndian,
  BigEndian
};

// Reads one value of a PLY type, from binary data or a text token, as a double (exact for
// every PLY integer type).
class PlyValues
{
public:
  PlyValues(const std::string& bytes, size_t start, PlyFormat format)
    : Bytes(bytes)
    , Position(start)
    , Format(format)
    , Text(bytes.data(), bytes.size(), start)
  {
    const std::uint16_t probe = 1;
    unsigned char first = 0;
    std::memcpy(&first, &probe, 1);
    const bool hostLittle = first == 1;
    this->Swap = format != PlyFormat::ASCII && (format == PlyFormat::LittleEndian) != hostLittle;
  }

  size_t Remaining() const
  {
    return this->Format == PlyFormat::ASCII ? this->Text.Remaining()
                                            : this->Bytes.size() - this->Position;
  }

  // False at the end of the data; false with @p bad set for a token that is no such number.
  bool Read(PlyType type, double& value, bool& bad)
  {
    bad = false;
    if (this->Format == PlyFormat::ASCII)
    {
      std::string_view token;
      if (!this->Text.Next(token))
      {
        return false;
      }
      if (IsPlyInteger(type))
      {
        std::int64_t integer = 0;
        if (!ParseInteger(token, integer))
        {
          bad = true;
          this->BadToken = std::string(token);
          return false;
        }
        value = static_cast<double>(integer);
        return true;
      }
      if (!ParseDouble(token, value))
      {
        bad = true;
        this->BadToken = std::string(token);
        return false;
      }
      return true;
    }
    const size_t size = PlySize(type);
    if (this->Bytes.size() - this->Position < size)
    {
      return false;
    }
    unsigned char raw[8];
    std::memcpy(raw, this->Bytes.data() + this->Position, size);
    this->Position += size;
    if (this->Swap)
    {
      std::reverse(raw, raw + size);
    }
    switch (type)
    {
      case PlyType::Int8:
        value = static_cast<std::int8_t>(raw[0]);
        break;
      case PlyType::UInt8:
        value = raw[0];
        break;
      case PlyType::Int16:
        value = Get<std::int16_t>(raw);
        break;
      case PlyType::UInt16:
        value = Get<std::uint16_t>(raw);
        break;
      case PlyType::Int32:
        value = Get<std::int32_t>(raw);
        break;
      case PlyType::UInt32:
        value = Get<std::uint32_t>(raw);
        break;
      case PlyType::Float32:
        value = Get<float>(raw);
        break;
      default:
        value = Get<double>(raw);
        break;
    }
    return true;
  }

  /// What follows the values read so far.
  std::string_view Rest() const
  {
    const size_t at = this->Format == PlyFormat::ASCII ? this->Bytes.size() - this->Text.Remaining()
                                                       : this->Position;
    return std::string_view(this->Bytes).substr(std::min(at, this->Bytes.size()));
  }

  std::string BadToken;

private:
  template <typename T>
  static T Get(const unsigned char* raw)
  {
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }

  const std::string& Bytes;
  size_t Position;
  PlyFormat Format;
  Tokens Text;
  bool Swap = false;
};

bool ParsePlyHeader(const std::string& bytes, PlyFormat& format, std::vector<PlyElement>& elements,
  size_t& dataStart, std::string& error)
{
  if (bytes.compare(0, 4, "ply\n") != 0 && bytes.compare(0, 5, "ply\r\n") != 0)
  {
    error = "not a PLY file: it does not start with a 'ply' line";
    return false;
  }
  bool hasFormat = false;
  size_t position = 0;
  int lineNumber = 0;
  while (true)
  {
    const size_t end = bytes.find('\n', position);
    if (end == std::string::npos)
    {
      error = "bad PLY header: it has no end_header line";
      return false;
    }
    std::string_view line(bytes.data() + position, end - position);
    position = end + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r')
    {
      line.remove_suffix(1);
    }
    for (const char c : line)
    {
      const auto u = static_cast<unsigned char>(c);
      if ((u < 0x20 && c != '\t') || u == 0x7f)
      {
        error = "bad PLY header: line " + std::to_string(lineNumber) +
          " holds binary bytes (no end_header before the data?)";
        return false;
      }
    }
    if (lineNumber == 1)
    {
      continue; // "ply"
    }
    Tokens tokens(line.data(), line.size());
    std::vector<std::string_view> words;
    std::string_view word;
    while (tokens.Next(word))
    {
      words.push_back(word);
    }
    if (words.empty())
    {
      continue;
    }
    const std::string where = "bad PLY header line " + std::to_string(lineNumber) + " '" +
      Shown(line) + "': ";
    if (words[0] == "comment" || words[0] == "obj_info")
    {
      continue;
    }
    if (words[0] == "end_header")
    {
      break;
    }
    if (words[0] == "format")
    {
      if (words.size() != 3 || hasFormat)
      {
        error = where + "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'";
        return false;
      }
      if (words[1] == "ascii")
      {
        format = PlyFormat::ASCII;
      }
      else if (words[1] == "binary_little_endian")
      {
        format = PlyFormat::LittleEndian;
      }
      else if (words[1] == "binary_big_endian")
      {
        format = PlyFormat::BigEndian;
      }
      else
      {
        error = where + "unknown format";
        return false;
      }
      hasFormat = true;
      continue;
    }
    if (words[0] == "element")
    {
      PlyElement element;
      if (words.size() != 3 || !ParseCount(words[2], element.Count))
      {
        error = where + "expected 'element NAME COUNT' with a whole COUNT from 0 to 2^62";
        return false;
      }
      element.Name = std::string(words[1]);
      for (const auto& other : elements)
      {
        if (other.Name == element.Name)
        {
          error = where + "a second element '" + element.Name + "'";
          return false;
        }
      }
      elements.push_back(element);
      continue;
    }
    if (words[0] == "property")
    {
      if (elements.empty())
      {
        error = where + "a property before any element";
        return false;
      }
      PlyProperty property;
      if (words.size() == 5 && words[1] == "list")
      {
        property.IsList = true;
        property.CountType = PlyTypeOf(words[2]);
        property.Type = PlyTypeOf(words[3]);
        property.Name = std::string(words[4]);
        if (property.CountType == PlyType::Invalid || property.Type == PlyType::Invalid ||
          !IsPlyInteger(property.CountType))
        {
          error = where + "unknown type, or a list count that is not an integer type";
          return false;
        }
      }
      else if (words.size() == 3 && words[1] != "list")
      {
        property.Type = PlyTypeOf(words[1]);
        property.Name = std::string(words[2]);
        if (property.Type == PlyType::Invalid)
        {
          error = where + "unknown type '" + Shown(words[1]) + "'";
          return false;
        }
      }
      else
      {
        error = where + "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'";
        return false;
      }
      elements.back().Properties.push_back(property);
      continue;
    }
    error = where + "unknown keyword";
    return false;
  }
  if (!hasFormat)
  {
    error = "bad PLY header: it has no format line";
    return false;
  }
  dataStart = position;
  return true;
}

}

vtkSmartPointer<vtkPolyData> ReadPLYFile(const std::string& path, std::string& error)
{
  std::string bytes;
  if (!ReadBytes(path, bytes, error))
  {
    return nullptr;
  }
  PlyFormat format = PlyFormat::ASCII;
  std::vector<PlyElement> elements;
  size_t dataStart = 0;
  if (!ParsePlyHeader(bytes, format, elements, dataStart, error))
  {
    return nullptr;
  }

  // Which element and properties hold the points and the faces.
  const PlyElement* vertexElement = nullptr;
  const PlyElement* faceElement = nullptr;
  int xyz[3] = { -1, -1, -1 };
  int indices = -1;
  bool doublePoints = false;
  for (const auto& element : elements)
  {
    if (element.Name == "vertex")
    {
      vertexElement = &element;
      for (size_t p = 0; p < element.Properties.size(); ++p)
      {
        const auto& property = element.Properties[p];
        const int axis = property.Name == "x" ? 0
          : property.Name == "y"              ? 1
          : property.Name == "z"              ? 2
                                              : -1;
        if (axis >= 0 && !property.IsList && xyz[axis] < 0)
        {
          xyz[axis] = static_cast<int>(p);
          doublePoints = doublePoints || property.Type == PlyType::Float64 ||
            property.Type == PlyType::Int32 || property.Type == PlyType::UInt32;
        }
      }
    }
    else if (element.Name == "face")
    {
      faceElement = &element;
      for (size_t p = 0; p < element.Properties.size(); ++p)
      {
        const auto& property = element.Properties[p];
        if (property.IsList &&
          (property.Name == "vertex_indices" || property.Name == "vertex_index") && indices < 0)
        {
          indices = static_cast<int>(p);
        }
      }
    }
  }
  if (!vertexElement)
  {
    error = "bad PLY header: it declares no vertex element";
    return nullptr;
  }
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)
  {
    error = "bad PLY header: the vertex element has no x, y and z properties";
    return nullptr;
  }
  if (faceElement && faceElement->Count > 0 && indices < 0)
  {
    error = "bad PLY header: the face element has no vertex_indices (or vertex_index) list";
    return nullptr;
  }

  // Every element's items need some bytes (a face at least its 3 indices): the counts against
  // what follows the header, before anything is allocated.
  const size_t available = bytes.size() - dataStart;
  long double needed = 0.0L;
  for (const auto& element : elements)
  {
    size_t perItem = 0;
    for (size_t p = 0; p < element.Properties.size(); ++p)
    {
      const auto& property = element.Properties[p];
      const bool faceIndices = &element == faceElement && static_cast<int>(p) == indices;
      if (format == PlyFormat::ASCII)
      {
        perItem += faceIndices ? 8 : 2;
      }
      else
      {
        perItem += PlySize(property.IsList ? property.CountType : property.Type) +
          (faceIndices ? 3 * PlySize(property.Type) : 0);
      }
    }
    needed += static_cast<long double>(element.Count) * perItem;
  }
  if (needed > static_cast<long double>(available) + 1.0L)
  {
    std::string declared;
    for (const auto& element : elements)
    {
      declared += (declared.empty() ? "" : ", ") + std::string("element ") + Shown(element.Name) +
        " " + std::to_string(element.Count);
    }
    error = "truncated, or counts beyond the data: the header declares " + declared +
      ", which need at least " + std::to_string(static_cast<std::uint64_t>(needed)) +
      " bytes, but " + std::to_string(available) + " follow the header";
    return nullptr;
  }

  const vtkIdType pointCount = static_cast<vtkIdType>(vertexElement->Count);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataType(doublePoints ? VTK_DOUBLE : VTK_FLOAT);
  points->SetNumberOfPoints(pointCount);
  std::vector<vtkIdType> offsets(1, 0);
  std::vector<vtkIdType> connectivity;
  if (faceElement)
  {
    offsets.reserve(static_cast<size_t>(faceElement->Count) + 1);
    connectivity.reserve(static_cast<size_t>(faceElement->Count) * 3);
  }

  PlyValues values(bytes, dataStart, format);
  for (const auto& element : elements)
  {
    if (element.Properties.empty())
    {
      continue; // no data, however many items it declares
    }
    const bool isVertex = &element == vertexElement;
    const bool isFace = &element == faceElement;
    for (std::uint64_t item = 0; item < element.Count; ++item)
    {
      double point[3] = { 0.0, 0.0, 0.0 };
      for (size_t p = 0; p < element.Properties.size(); ++p)
      {
        const auto& property = element.Properties[p];
        auto where = [&]()
        {
          return Shown(element.Name) + " " + std::to_string(item) + " of " +
            std::to_string(element.Count) + ", property " + Shown(property.Name);
        };
        double value = 0.0;
        bool bad = false;
        if (!values.Read(property.IsList ? property.CountType : property.Type, value, bad))
        {
          error = bad ? "bad number '" + Shown(values.BadToken) + "' in " + where()
                      : "truncated: the data ends in " + where();
          return nullptr;
        }
        if (!property.IsList)
        {
          if (isVertex && (static_cast<int>(p) == xyz[0] || static_cast<int>(p) == xyz[1] ||
                            static_cast<int>(p) == xyz[2]))
          {
            if (!std::isfinite(value))
            {
              error = "vertex " + std::to_string(item) + " has a coordinate that is not finite";
              return nullptr;
            }
            point[static_cast<int>(p) == xyz[0] ? 0 : static_cast<int>(p) == xyz[1] ? 1 : 2] =
              value;
          }
          continue;
        }
        const bool isIndices = isFace && static_cast<int>(p) == indices;
        if (value < 0.0)
        {
          error = "the list of " + where() + " has a negative length (" +
            std::to_string(static_cast<long long>(value)) + ")";
          return nullptr;
        }
        const auto length = static_cast<std::uint64_t>(value);
        const size_t perValue = format == PlyFormat::ASCII ? 2 : PlySize(property.Type);
        if (static_cast<long double>(length) * perValue >
          static_cast<long double>(values.Remaining()) + 1.0L)
        {
          error = "truncated: the list of " + where() + " has " + std::to_string(length) +
            " values, more than the rest of the file holds";
          return nullptr;
        }
        if (isIndices && length < 3)
        {
          error = "face " + std::to_string(item) + " has " + std::to_string(length) +
            " vertices; a face needs at least 3";
          return nullptr;
        }
        for (std::uint64_t i = 0; i < length; ++i)
        {
          if (!values.Read(property.Type, value, bad))
          {
            error = bad ? "bad number '" + Shown(values.BadToken) + "' in " + where()
                        : "truncated: the data ends in " + where();
            return nullptr;
          }
          if (isIndices)
          {
            if (!(value >= 0.0 && value < static_cast<double>(pointCount)) ||
              value != std::floor(value))
            {
              std::string shown = std::to_string(value);
              if (std::isfinite(value) && value == std::floor(value) && std::abs(value) < 9e18)
              {
                shown = std::to_string(static_cast<long long>(value));
              }
              error = "face " + std::to_string(item) + " refers to vertex " + shown +
                ", but there are " + std::to_string(pointCount) + " vertices";
              return nullptr;
            }
            connectivity.push_back(static_cast<vtkIdType>(value));
          }
        }
        if (isIndices)
        {
          offsets.push_back(static_cast<vtkIdType>(connectivity.size()));
        }
      }
      if (isVertex)
      {
        points->SetPoint(static_cast<vtkIdType>(item), point);
      }
    }
  }
  // Data past the declared counts means the header is wrong about the file: refused rather
  // than dropped (whitespace, such as a final newline, is not data).
  const std::string_view rest = values.Rest();
  const size_t extra = rest.find_first_not_of(" \t\r\n\f\v");
  if (extra != std::string_view::npos)
  {
    error = "data past the declared counts: " + std::to_string(rest.size() - extra) +
      " bytes follow the last element the header declares (its counts are too small)";
    return nullptr;
  }
  return MakePolyData(points, offsets, connectivity);
}

// ---------------------------------------------------------------------------------------------
// STL

namespace
{

// Merges the triangles' corners into shared points (exactly equal coordinates, as VTK's STL
// reader does), numbered in the order they first appear.
class PointMerger
{
public:
  explicit PointMerger(size_t expected)
  {
    this->Ids.reserve(expected);
    this->Points->SetDataType(VTK_FLOAT);
    this->Points->Allocate(static_cast<vtkIdType>(expected));
  }

  vtkIdType Insert(const float xyz[3])
  {
    Key key;
    for (int i = 0; i < 3; ++i)
    {
      const float value = xyz[i] == 0.0f ? 0.0f : xyz[i]; // -0 and +0 are one point
      std::memcpy(&key.Bits[i], &value, sizeof(float));
    }
    const auto found = this->Ids.find(key);
    if (found != this->Ids.end())
    {
      return found->second;
    }
    const vtkIdType id = this->Points->InsertNextPoint(xyz[0], xyz[1], xyz[2]);
    this->Ids.emplace(key, id);
    return id;
  }

  vtkPoints* GetPoints() { return this->Points; }

private:
  struct Key
  {
    std::uint32_t Bits[3];
    bool operator==(const Key& other) const
    {
      return this->Bits[0] == other.Bits[0] && this->Bits[1] == other.Bits[1] &&
        this->Bits[2] == other.Bits[2];
    }
  };
  struct Hash
  {
    size_t operator()(const Key& key) const
    {
      std::uint64_t h = 1469598103934665603ull;
      for (const auto bits : key.Bits)
      {
        h = (h ^ bits) * 1099511628211ull;
      }
      return static_cast<size_t>(h ^ (h >> 29));
    }
  };
  std::unordered_map<Key, vtkIdType, Hash> Ids;
  vtkNew<vtkPoints> Points;
};

// Adds a triangle unless two of its corners merged into one point (as VTK's reader).
void AddTriangle(PointMerger& merger, const float corners[3][3], std::vector<vtkIdType>& offsets,
  std::vector<vtkIdType>& connectivity)
{
  vtkIdType ids[3];
  for (int c = 0; c < 3; ++c)
  {
    ids[c] = merger.Insert(corners[c]);
  }
  if (ids[0] != ids[1] && ids[1] != ids[2] && ids[0] != ids[2])
  {
    connectivity.insert(connectivity.end(), ids, ids + 3);
    offsets.push_back(static_cast<vtkIdType>(connectivity.size()));
  }
}

bool ReadASCIISTL(const std::string& bytes, PointMerger& merger, std::vector<vtkIdType>& offsets,
  std::vector<vtkIdType>& connectivity, std::string& error)
{
  Tokens tokens(bytes.data(), bytes.size());
  std::string_view token;
  std::uint64_t facet = 0;
  auto expect = [&](const char* word)
  {
    if (!tokens.Next(token))
    {
      error = "truncated: the file ends in facet " + std::to_string(facet) + " where '" + word +
        "' was expected";
      return false;
    }
    if (LowerCase(token) != word)
    {
      error = "facet " + std::to_string(facet) + ": '" + Shown(token) + "' where '" + word +
        "' was expected";
      return false;
    }
    return true;
  };
  auto number = [&](float& value)
  {
    double parsed = 0.0;
    if (!tokens.Next(token))
    {
      error = "truncated: the file ends in facet " + std::to_string(facet);
      return false;
    }
    if (!ParseDouble(token, parsed))
    {
      error = "facet " + std::to_string(facet) + ": '" + Shown(token) + "' is not a number";
      return false;
    }
    value = static_cast<float>(parsed);
    if (!std::isfinite(value))
    {
      error = "facet " + std::to_string(facet) + " has a coordinate that is not finite";
      return false;
    }
    return true;
  };
  bool inSolid = false;
  while (tokens.Next(token))
  {
    const std::string word = LowerCase(token);
    if (word == "solid")
    {
      tokens.RestOfLine();
      inSolid = true;
      continue;
    }
    if (word == "endsolid")
    {
      tokens.RestOfLine();
      inSolid = false;
      continue;
    }
    if (word != "facet" || !inSolid)
    {
      error = "'" + Shown(token) + "' where 'facet' or 'endsolid' was expected (after " +
        Count(facet, "facets") + ")";
      return false;
    }
    float corners[3][3];
    if (!expect("normal"))
    {
      return false;
    }
    for (int i = 0; i < 3; ++i)
    {
      double ignored = 0.0;
      if (!tokens.Next(token))
      {
        error = "truncated: the file ends in facet " + std::to_string(facet);
        return false;
      }
      if (!ParseDouble(token, ignored))
      {
        error = "facet " + std::to_string(facet) + ": bad normal '" + Shown(token) + "'";
        return false;
      }
    }
    if (!expect("outer") || !expect("loop"))
    {
      return false;
    }
    for (int c = 0; c < 3; ++c)
    {
      if (!expect("vertex") || !number(corners[c][0]) || !number(corners[c][1]) ||
        !number(corners[c][2]))
      {
        if (error.find("where 'vertex'") != std::string::npos && c < 3)
        {
          error = "facet " + std::to_string(facet) + " has " + std::to_string(c) +
            " vertices; a facet needs 3";
        }
        return false;
      }
    }
    if (!tokens.Next(token) || LowerCase(token) != "endloop")
    {
      error = "facet " + std::to_string(facet) +
        (LowerCase(token) == "vertex" ? " has more than 3 vertices; a facet has 3"
                                      : ": truncated or malformed, 'endloop' expected");
      return false;
    }
    if (!expect("endfacet"))
    {
      return false;
    }
    AddTriangle(merger, corners, offsets, connectivity);
    ++facet;
  }
  if (facet == 0)
  {
    error = "truncated or empty: the ASCII STL has no facets";
    return false;
  }
  return true;
}

}

vtkSmartPointer<vtkPolyData> ReadSTLFile(const std::string& path, std::string& error)
{
  std::string bytes;
  if (!ReadBytes(path, bytes, error))
  {
    return nullptr;
  }
  std::vector<vtkIdType> offsets(1, 0);
  std::vector<vtkIdType> connectivity;
  std::uint64_t declared = 0;
  bool binary = false;
  if (bytes.size() >= 84)
  {
    std::uint32_t count = 0;
    for (int i = 3; i >= 0; --i)
    {
      count = (count << 8) | static_cast<unsigned char>(bytes[80 + i]);
    }
    declared = count;
    binary = bytes.size() == 84 + 50 * declared;
  }
  size_t start = 0;
  while (start < bytes.size() && IsSpace(bytes[start]))
  {
    ++start;
  }
  const bool text = LowerCase(std::string_view(bytes).substr(start, 5)) == "solid";
  if (!binary && text)
  {
    PointMerger merger(bytes.size() / 200);
    if (!ReadASCIISTL(bytes, merger, offsets, connectivity, error))
    {
      return nullptr;
    }
    return MakePolyData(merger.GetPoints(), offsets, connectivity);
  }
  if (!binary)
  {
    if (bytes.size() < 84)
    {
      error = "not an STL file: it does not start with 'solid' (ASCII STL) and is shorter than "
              "the 84 bytes of a binary STL header";
    }
    else
    {
      error = std::string(bytes.size() < 84 + 50 * declared ? "truncated" : "not a valid STL") +
        ": the binary STL header declares " + Count(declared, "triangles") + ", which take " +
        std::to_string(84 + 50 * declared) + " bytes, but the file has " +
        std::to_string(bytes.size()) + " (and it does not start with 'solid' as ASCII STL does)";
    }
    return nullptr;
  }
  PointMerger merger(static_cast<size_t>(declared) / 2);
  offsets.reserve(static_cast<size_t>(declared) + 1);
  connectivity.reserve(static_cast<size_t>(declared) * 3);
  const std::uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  const bool swap = first != 1;
  for (std::uint64_t t = 0; t < declared; ++t)
  {
    const char* record = bytes.data() + 84 + 50 * t;
    float corners[3][3];
    for (int c = 0; c < 3; ++c)
    {
      for (int i = 0; i < 3; ++i)
      {
        unsigned char raw[4];
        std::memcpy(raw, record + 12 + 12 * c + 4 * i, 4);
        if (swap)
        {
          std::reverse(raw, raw + 4);
        }
        std::memcpy(&corners[c][i], raw, 4);
        if (!std::isfinite(corners[c][i]))
        {
          error = "triangle " + std::to_string(t) + " has a coordinate that is not finite";
          return nullptr;
        }
      }
    }
    AddTriangle(merger, corners, offsets, connectivity);
  }
  return MakePolyData(merger.GetPoints(), offsets, connectivity);
}

// ---------------------------------------------------------------------------------------------
// OBJ

vtkSmartPointer<vtkPolyData> ReadOBJFile(const std::string& path, std::string& error)
{
  std::string bytes;
  if (!ReadBytes(path, bytes, error))
  {
    return nullptr;
  }
  std::vector<double> coordinates; // double, as VTK's OBJ reader
  std::vector<vtkIdType> offsets(1, 0);
  std::vector<vtkIdType> connectivity;
  std::vector<std::pair<std::uint64_t, std::int64_t>> forward; // line, id of later vertices
  size_t position = 0;
  std::uint64_t lineNumber = 0;
  while (position < bytes.size())
  {
    size_t end = bytes.find('\n', position);
    if (end == std::string::npos)
    {
      end = bytes.size();
    }
    std::string_view line(bytes.data() + position, end - position);
    position = end + 1;
    ++lineNumber;
    for (const char c : line)
    {
      const auto u = static_cast<unsigned char>(c);
      if ((u < 0x20 && !IsSpace(c)) || u == 0x7f)
      {
        error = "not an OBJ text file: line " + std::to_string(lineNumber) + " holds binary bytes";
        return nullptr;
      }
    }
    Tokens tokens(line.data(), line.size());
    std::string_view keyword;
    if (!tokens.Next(keyword))
    {
      continue;
    }
    auto where = [&]()
    { return "line " + std::to_string(lineNumber) + " '" + Shown(line) + "': "; };
    if (keyword == "v")
    {
      std::string_view token;
      for (int i = 0; i < 3; ++i)
      {
        double value = 0.0;
        if (!tokens.Next(token) || !ParseDouble(token, value))
        {
          error = where() + "a vertex needs three numbers";
          return nullptr;
        }
        if (!std::isfinite(value))
        {
          error = where() + "a coordinate that is not finite";
          return nullptr;
        }
        coordinates.push_back(value);
      }
    }
    else if (keyword == "f")
    {
      const auto defined = static_cast<std::int64_t>(coordinates.size() / 3);
      std::string_view token;
      size_t corners = 0;
      while (tokens.Next(token))
      {
        const std::string_view index = token.substr(0, token.find('/'));
        std::int64_t value = 0;
        if (!ParseInteger(index, value) || value == 0)
        {
          error = where() + "'" + Shown(token) + "' is not a vertex number (1, 2, ... or -1, ...)";
          return nullptr;
        }
        const std::int64_t id = value < 0 ? defined + value : value - 1;
        if (id < 0)
        {
          error = where() + "vertex " + std::to_string(value) + " is before the first vertex";
          return nullptr;
        }
        if (id >= defined)
        {
          forward.emplace_back(lineNumber, id);
        }
        connectivity.push_back(static_cast<vtkIdType>(id));
        ++corners;
      }
      if (corners < 3)
      {
        error = where() + "a face needs at least 3 vertices";
        return nullptr;
      }
      offsets.push_back(static_cast<vtkIdType>(connectivity.size()));
    }
    // vt, vn, g, o, s, usemtl, mtllib, l, p, comments: not needed for smoothing.
  }
  const auto count = static_cast<std::int64_t>(coordinates.size() / 3);
  for (const auto& entry : forward)
  {
    if (entry.second >= count)
    {
      error = "line " + std::to_string(entry.first) + ": a face refers to vertex " +
        std::to_string(entry.second + 1) + ", but there are " + std::to_string(count) + " vertices";
      return nullptr;
    }
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataType(VTK_DOUBLE);
  points->SetNumberOfPoints(count);
  std::copy(coordinates.begin(), coordinates.end(),
    static_cast<double*>(points->GetData()->GetVoidPointer(0)));
  return MakePolyData(points, offsets, connectivity);
}

// ---------------------------------------------------------------------------------------------
// Legacy VTK: the declared counts against the file's size.

namespace
{

class LegacyWalker
{
public:
  LegacyWalker(const std::string& bytes)
    : Bytes(bytes)
  {
  }

  bool Run(std::string& error);

private:
  // The next non-empty line (keywords stand on lines of their own), false at the end.
  bool NextLine(std::vector<std::string_view>& words)
  {
    words.clear();
    while (this->Position < this->Bytes.size())
    {
      size_t end = this->Bytes.find('\n', this->Position);
      if (end == std::string::npos)
      {
        end = this->Bytes.size();
      }
      std::string_view line(this->Bytes.data() + this->Position, end - this->Position);
      this->Position = end + 1;
      Tokens tokens(line.data(), line.size());
      std::string_view word;
      while (tokens.Next(word))
      {
        words.push_back(word);
      }
      if (!words.empty())
      {
        return true;
      }
    }
    return false;
  }

  // Skips @p values values of @p type (ASCII: tokens; binary: bytes), after checking that the
  // rest of the file can hold them.
  bool Skip(long double values, const std::string& type, const std::string& what,
    std::string& error)
  {
    const size_t remaining =
      this->Position < this->Bytes.size() ? this->Bytes.size() - this->Position : 0;
    if (values < 0)
    {
      error = what + " declares a negative count";
      return false;
    }
    long double bytesNeeded = 0;
    const size_t size = TypeSize(type);
    if (size == 0 && type != "string" && type != "utf8_string" && type != "variant")
    {
      // (VTK's reader would match the type by its first letters, or fail on it.)
      error = what + ": unknown data type '" + Shown(type) + "'";
      return false;
    }
    if (size == 0)
    {
      this->Stopped = true; // strings and other variable-length data: VTK checks the rest
      return true;
    }
    if (this->Binary)
    {
      bytesNeeded = type == "bit" ? std::ceil(values / 8) : values * size;
    }
    else
    {
      bytesNeeded = 2 * values - 1;
    }
    if (bytesNeeded > static_cast<long double>(remaining))
    {
      error = "truncated, or a count beyond the data: " + what + " declares " +
        std::to_string(static_cast<std::uint64_t>(std::min<long double>(values, 1e19L))) +
        " values, which need at least " +
        std::to_string(static_cast<std::uint64_t>(std::min<long double>(bytesNeeded, 1e19L))) +
        " bytes, but " + std::to_string(remaining) + " remain";
      return false;
    }
    if (this->Binary)
    {
      this->Position += static_cast<size_t>(bytesNeeded);
      return true;
    }
    if (values < 1)
    {
      return true;
    }
    Tokens tokens(this->Bytes.data(), this->Bytes.size(), this->Position);
    std::string_view token;
    // VTK reads the values of an integer type as integers: "5.5" or "1e-400" there, or a value
    // beyond the type, sends its reader down error paths that leak or misread.
    const bool integers = type != "float" && type != "double";
    for (std::uint64_t i = 0; i < static_cast<std::uint64_t>(values); ++i)
    {
      if (!tokens.Next(token))
      {
        error = "truncated: " + what + " ends after " + std::to_string(i) + " of " +
          std::to_string(static_cast<std::uint64_t>(values)) + " values";
        return false;
      }
      double number = 0.0;
      if (integers && !this->IsInteger(token, size, type))
      {
        error = what + ": value " + std::to_string(i + 1) + " is '" + Shown(token) +
          "', not a whole number that fits its type (" + type + ")";
        return false;
      }
      if (!ParseDouble(token, number))
      {
        error = what + " declares " + std::to_string(static_cast<std::uint64_t>(values)) +
          " values, but value " + std::to_string(i + 1) + " is '" + Shown(token) +
          "', not a number: fewer values than declared, or a bad one";
        return false;
      }
      if (!std::isfinite(number))
      {
        // VTK's reader cannot read these either; coordinates must be finite anyway.
        error = what + ": value " + std::to_string(i + 1) + " is '" + Shown(token) +
          "', which is not finite";
        return false;
      }
    }
    this->Position = static_cast<size_t>(token.data() + token.size() - this->Bytes.data());
    return true;
  }

  // The cells of a file before version 5: @p size ints, each cell its number of points then its
  // ids. VTK's reader trusts the numbers of points (and reads past its buffer on a wrong one):
  // they must add up to @p size, in @p cells cells.
  bool SkipLegacyCells(long double cells, long double size, const std::string& what,
    std::string& error)
  {
    const size_t start = this->Position;
    if (!this->Skip(size, "int", what, error))
    {
      return false;
    }
    const size_t end = this->Position;
    const auto values = static_cast<std::uint64_t>(size);
    Tokens tokens(this->Bytes.data(), end, start);
    std::string_view token;
    std::uint64_t index = 0, cell = 0;
    auto value = [&](std::int64_t& number)
    {
      if (this->Binary)
      {
        unsigned char raw[4];
        std::memcpy(raw, this->Bytes.data() + start + 4 * index, 4);
        number = static_cast<std::int32_t>((std::uint32_t(raw[0]) << 24) |
          (std::uint32_t(raw[1]) << 16) | (std::uint32_t(raw[2]) << 8) | raw[3]);
        return true;
      }
      return tokens.Next(token) && ParseInteger(token, number);
    };
    while (index < values)
    {
      std::int64_t points = 0;
      if (!value(points))
      {
        error = what + ": '" + Shown(token) + "' is not an integer";
        return false;
      }
      if (points < 0 || static_cast<std::uint64_t>(points) > values - index - 1)
      {
        error = what + ": cell " + std::to_string(cell) + " declares " + std::to_string(points) +
          " points, which do not fit in the " + std::to_string(values) + " values of the section";
        return false;
      }
      // The ids: checked against the points once read.
      for (std::int64_t i = 0; i < points && !this->Binary; ++i)
      {
        tokens.Next(token);
      }
      index += static_cast<std::uint64_t>(points) + 1;
      ++cell;
    }
    if (cell != static_cast<std::uint64_t>(cells))
    {
      error = what + " declares " + std::to_string(static_cast<std::uint64_t>(cells)) +
        " cells, but its data hold " + std::to_string(cell);
      return false;
    }
    return true;
  }

  // The index of the first of the ints from @p start to @p end (a section skipped already) that
  // is @p value, -1 if none is.
  std::int64_t FindValue(size_t start, size_t end, std::int64_t value) const
  {
    if (this->Binary)
    {
      for (size_t at = start, index = 0; at + 4 <= end; at += 4, ++index)
      {
        const auto* raw = reinterpret_cast<const unsigned char*>(this->Bytes.data() + at);
        const auto number = static_cast<std::int32_t>((std::uint32_t(raw[0]) << 24) |
          (std::uint32_t(raw[1]) << 16) | (std::uint32_t(raw[2]) << 8) | raw[3]);
        if (number == value)
        {
          return static_cast<std::int64_t>(index);
        }
      }
      return -1;
    }
    Tokens tokens(this->Bytes.data(), end, start);
    std::string_view token;
    for (std::int64_t index = 0; tokens.Next(token); ++index)
    {
      std::int64_t number = 0;
      if (ParseInteger(token, number) && number == value)
      {
        return index;
      }
    }
    return -1;
  }

  // Whether @p token is a whole number within the integer type @p type of @p size bytes (the
  // unsigned ones from 0; "long" as wide as on this machine).
  static bool IsInteger(std::string_view token, size_t size, const std::string& type)
  {
    const bool isUnsigned = type.compare(0, 8, "unsigned") == 0 || type == "vtktypeuint64";
    std::int64_t value = 0;
    if (!ParseInteger(token, value))
    {
      // Beyond the int64s: only an unsigned 64-bit type holds it.
      std::uint64_t big = 0;
      const auto result = std::from_chars(token.data(), token.data() + token.size(), big);
      return isUnsigned && (type == "unsigned_long" || size >= 8) && result.ec == std::errc() &&
        result.ptr == token.data() + token.size();
    }
    if (isUnsigned && value < 0)
    {
      return false;
    }
    if (type == "bit")
    {
      return value == 0 || value == 1;
    }
    if (type == "long" || type == "unsigned_long" || type == "vtkidtype" || size >= 8)
    {
      return true;
    }
    const int bits = static_cast<int>(8 * size);
    const std::int64_t low = isUnsigned ? 0 : -(std::int64_t(1) << (bits - 1));
    const std::int64_t high =
      isUnsigned ? (std::int64_t(1) << bits) - 1 : (std::int64_t(1) << (bits - 1)) - 1;
    return value >= low && value <= high;
  }

  // METADATA: lines up to an empty one.
  void SkipMetadata()
  {
    while (this->Position < this->Bytes.size())
    {
      size_t end = this->Bytes.find('\n', this->Position);
      if (end == std::string::npos)
      {
        end = this->Bytes.size();
      }
      const std::string_view line(this->Bytes.data() + this->Position, end - this->Position);
      this->Position = end + 1;
      if (line.find_first_not_of(" \t\r") == std::string_view::npos)
      {
        return;
      }
    }
  }

  static size_t TypeSize(const std::string& type)
  {
    static const std::pair<const char*, size_t> sizes[] = { { "bit", 1 },
      { "unsigned_char", 1 }, { "char", 1 }, { "signed_char", 1 }, { "short", 2 },
      { "unsigned_short", 2 }, { "int", 4 }, { "unsigned_int", 4 }, { "long", sizeof(long) },
      { "unsigned_long", sizeof(unsigned long) }, { "float", 4 }, { "double", 8 }, { "vtktypeint64", 8 },
      { "vtktypeuint64", 8 }, { "vtkidtype", 4 } };
    for (const auto& entry : sizes)
    {
      if (type == entry.first)
      {
        return entry.second;
      }
    }
    return 0;
  }

  bool Count(std::string_view word, long double& value, const std::string& what,
    std::string& error)
  {
    std::int64_t parsed = 0;
    if (!ParseInteger(word, parsed) || parsed < 0)
    {
      error = what + ": '" + Shown(word) + "' is not a count (a whole number, 0 or more)";
      return false;
    }
    value = static_cast<long double>(parsed);
    return true;
  }

  const std::string& Bytes;
  size_t Position = 0;
  bool Binary = false;
  bool Stopped = false;
  std::string DataSet;             // the DATASET line's type, lower case
  long double CellsDeclared = -1;  // the cells of an unstructured grid's CELLS line
  bool HasCellTypes = false;
};

bool LegacyWalker::Run(std::string& error)
{
  std::vector<std::string_view> words;
  // Line 1: "# vtk DataFile Version x.y"; line 2: a title; line 3: ASCII or BINARY.
  const size_t firstEnd = this->Bytes.find('\n');
  const std::string_view first(this->Bytes.data(),
    firstEnd == std::string::npos ? std::min<size_t>(this->Bytes.size(), 80) : firstEnd);
  const std::string lower = LowerCase(first);
  if (lower.compare(0, 22, "# vtk datafile version") != 0)
  {
    error = "not a legacy VTK file: the first line is not '# vtk DataFile Version x.y'";
    return false;
  }
  double version = 0.0;
  {
    Tokens rest(lower.data() + 22, lower.size() - 22);
    std::string_view token;
    if (rest.Next(token))
    {
      ParseDouble(token, version);
    }
  }
  const size_t titleEnd =
    firstEnd == std::string::npos ? firstEnd : this->Bytes.find('\n', firstEnd + 1);
  if (titleEnd == std::string::npos)
  {
    error = "truncated: the legacy VTK header ends before the ASCII/BINARY line";
    return false;
  }
  this->Position = titleEnd + 1;
  if (!this->NextLine(words))
  {
    error = "truncated: the legacy VTK header ends before the ASCII/BINARY line";
    return false;
  }
  const std::string mode = LowerCase(words[0]);
  if (mode != "ascii" && mode != "binary")
  {
    error = "bad legacy VTK header: '" + Shown(words[0]) + "' where ASCII or BINARY was expected";
    return false;
  }
  this->Binary = mode == "binary";
  long double attributeCount = 0;
  long double pendingOffsets = -1, pendingConnectivity = -1;
  while (!this->Stopped && this->NextLine(words))
  {
    const std::string keyword = LowerCase(words[0]);
    const std::string what = Shown(words[0]);
    auto word = [&](size_t i) { return i < words.size() ? words[i] : std::string_view(); };
    auto type = [&](size_t i) { return LowerCase(word(i)); };
    long double a = 0, b = 0;
    if (!keyword.empty() && (std::isdigit(static_cast<unsigned char>(keyword[0])) ||
                              keyword[0] == '-' || keyword[0] == '+' || keyword[0] == '.'))
    {
      error = "a number ('" + Shown(words[0]) + "') where a keyword was expected: the section " +
        "before it holds more values than it declares";
      return false;
    }
    // VTK's reader matches a keyword by its first letters ("CELLSxyz" is CELLS to it), then
    // trusts the numbers after it: a word that only starts with a keyword is refused.
    static const char* const keywords[] = { "dataset", "dimensions", "origin", "spacing",
      "aspect_ratio", "points", "x_coordinates", "y_coordinates", "z_coordinates", "vertices",
      "lines", "polygons", "triangle_strips", "cells", "offsets", "connectivity", "cell_types",
      "point_data", "cell_data", "scalars", "lookup_table", "color_scalars", "vectors",
      "normals", "tensors", "texture_coordinates", "global_ids", "pedigree_ids", "edge_flags",
      "field", "metadata" };
    for (const char* known : keywords)
    {
      const size_t length = std::strlen(known);
      if (keyword.size() > length && keyword.compare(0, length, known) == 0 &&
        !(std::strcmp(known, "tensors") == 0 && keyword == "tensors6"))
      {
        error = "'" + Shown(words[0]) + "' is not a keyword (VTK's reader would take it for " +
          LowerCase(known) + ")";
        std::transform(error.end() - static_cast<std::ptrdiff_t>(length) - 1, error.end() - 1,
          error.end() - static_cast<std::ptrdiff_t>(length) - 1,
          [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
        return false;
      }
    }
    if (keyword == "dataset")
    {
      static const char* const known[] = { "polydata", "unstructured_grid", "structured_grid",
        "rectilinear_grid", "structured_points" };
      this->DataSet = type(1);
      if (std::find_if(std::begin(known), std::end(known),
            [this](const char* name) { return this->DataSet == name; }) == std::end(known))
      {
        error = "unknown dataset type '" + Shown(word(1)) +
          "' (polysmooth reads POLYDATA, UNSTRUCTURED_GRID, STRUCTURED_GRID, RECTILINEAR_GRID "
          "and STRUCTURED_POINTS)";
        return false;
      }
      continue;
    }
    if (keyword == "dimensions")
    {
      long double c = 0;
      if (!this->Count(word(1), a, what, error) || !this->Count(word(2), b, what, error) ||
        !this->Count(word(3), c, what, error))
      {
        return false;
      }
      // An image's points are implicit: a few bytes can declare billions. At most a million,
      // or 64 per byte of the file.
      const long double limit =
        std::max<long double>(1e6L, 64.0L * static_cast<long double>(this->Bytes.size()));
      if (a * b * c > limit)
      {
        error = "DIMENSIONS " + std::string(word(1)) + " " + std::string(word(2)) + " " +
          std::string(word(3)) + " declares " +
          std::to_string(static_cast<std::uint64_t>(std::min<long double>(a * b * c, 1e19L))) +
          " points, more than the " + std::to_string(static_cast<std::uint64_t>(limit)) +
          " allowed for a file of " + std::to_string(this->Bytes.size()) + " bytes";
        return false;
      }
      continue;
    }
    if (keyword == "origin" || keyword == "spacing" || keyword == "aspect_ratio")
    {
      // An image's points come from these: three finite numbers.
      for (size_t i = 1; i <= 3; ++i)
      {
        double number = 0.0;
        if (!ParseDouble(word(i), number) || !std::isfinite(number))
        {
          error = what + " needs three finite numbers, but has '" + Shown(word(i)) + "'";
          return false;
        }
      }
      continue;
    }
    if (keyword == "points")
    {
      if (!this->Count(word(1), a, what, error) || !this->Skip(3 * a, type(2), what, error))
      {
        return false;
      }
      continue;
    }
    if (keyword == "x_coordinates" || keyword == "y_coordinates" || keyword == "z_coordinates")
    {
      if (!this->Count(word(1), a, what, error) || !this->Skip(a, type(2), what, error))
      {
        return false;
      }
      continue;
    }
    if (keyword == "vertices" || keyword == "lines" || keyword == "polygons" ||
      keyword == "triangle_strips" || keyword == "cells")
    {
      if (!this->Count(word(1), a, what, error) || !this->Count(word(2), b, what, error))
      {
        return false;
      }
      if (keyword == "cells")
      {
        // Version 5 and later: the count of offsets, one more than the cells.
        this->CellsDeclared = version >= 5.0 ? std::max<long double>(a - 1, 0) : a;
      }
      if (version >= 5.0)
      {
        pendingOffsets = a;
        pendingConnectivity = b;
      }
      else if (!this->SkipLegacyCells(a, b, what, error))
      {
        return false;
      }
      continue;
    }
    if (keyword == "offsets" || keyword == "connectivity")
    {
      const long double values = keyword == "offsets" ? pendingOffsets : pendingConnectivity;
      if (values < 0)
      {
        error = what + " without a cells line before it";
        return false;
      }
      if (!this->Skip(values, type(1), what, error))
      {
        return false;
      }
      continue;
    }
    if (keyword == "cell_types")
    {
      const size_t start = this->Position;
      if (!this->Count(word(1), a, what, error) || !this->Skip(a, "int", what, error))
      {
        return false;
      }
      // VTK's reader takes a polyhedron's faces apart while it reads (and crashes on a bad face
      // stream): a volume cell, refused here before that.
      const std::int64_t polyhedron = this->FindValue(start, this->Position, VTK_POLYHEDRON);
      if (polyhedron >= 0)
      {
        error = "cell " + std::to_string(polyhedron) +
          " is a polyhedron (CELL_TYPES 42), a volume cell: polysmooth reads surfaces; extract "
          "its boundary surface first (vtkGeometryFilter, ParaView's Extract Surface)";
        return false;
      }
      if (this->CellsDeclared >= 0 && a != this->CellsDeclared)
      {
        error = "CELL_TYPES declares " + std::to_string(static_cast<std::uint64_t>(a)) +
          " types, but CELLS declares " +
          std::to_string(static_cast<std::uint64_t>(this->CellsDeclared)) +
          " cells: each cell needs one type";
        return false;
      }
      this->HasCellTypes = true;
      continue;
    }
    if (keyword == "point_data" || keyword == "cell_data")
    {
      if (!this->Count(word(1), attributeCount, what, error))
      {
        return false;
      }
      continue;
    }
    if (keyword == "scalars")
    {
      long double components = 1;
      if (words.size() > 3 && !this->Count(word(3), components, what, error))
      {
        return false;
      }
      // "LOOKUP_TABLE name" follows.
      const size_t before = this->Position;
      std::vector<std::string_view> next;
      if (!this->NextLine(next) || LowerCase(next[0]) != "lookup_table" || next.size() != 2)
      {
        this->Position = before;
      }
      if (!this->Skip(attributeCount * components, type(2), what, error))
      {
        return false;
      }
      continue;
    }
    if (keyword == "lookup_table")
    {
      if (!this->Count(word(2), a, what, error) ||
        !this->Skip(4 * a, this->Binary ? "unsigned_char" : "float", what, error))
      {
        return false;
      }
      continue;
    }
    if (keyword == "color_scalars")
    {
      if (!this->Count(word(2), a, what, error) ||
        !this->Skip(attributeCount * a, this->Binary ? "unsigned_char" : "float", what, error))
      {
        return false;
      }
      continue;
    }
    if (keyword == "vectors" || keyword == "normals")
    {
      if (!this->Skip(3 * attributeCount, type(2), what, error))
      {
        return false;
      }
      continue;
    }
    if (keyword == "tensors" || keyword == "tensors6")
    {
      if (!this->Skip((keyword == "tensors" ? 9 : 6) * attributeCount, type(2), what, error))
      {
        return false;
      }
      continue;
    }
    if (keyword == "texture_coordinates")
    {
      if (!this->Count(word(2), a, what, error) ||
        !this->Skip(a * attributeCount, type(3), what, error))
      {
        return false;
      }
      continue;
    }
    if (keyword == "global_ids" || keyword == "pedigree_ids")
    {
      if (!this->Skip(attributeCount, type(2), what, error))
      {
        return false;
      }
      continue;
    }
    if (keyword == "field")
    {
      if (!this->Count(word(2), a, what, error))
      {
        return false;
      }
      for (std::uint64_t i = 0; i < static_cast<std::uint64_t>(a) && !this->Stopped; ++i)
      {
        if (!this->NextLine(words))
        {
          error = "truncated: FIELD ends after " + std::to_string(i) + " of its arrays";
          return false;
        }
        if (LowerCase(words[0]) == "null_array")
        {
          continue;
        }
        if (LowerCase(words[0]) == "metadata")
        {
          this->SkipMetadata();
          --i;
          continue;
        }
        long double components = 0, tuples = 0;
        if (!this->Count(word(1), components, "FIELD array", error) ||
          !this->Count(word(2), tuples, "FIELD array", error) ||
          !this->Skip(components * tuples, type(3), "FIELD array " + Shown(words[0]), error))
        {
          return false;
        }
      }
      continue;
    }
    if (keyword == "metadata")
    {
      this->SkipMetadata();
      continue;
    }
    if (keyword == "edge_flags" || keyword == "extent" || keyword == "blanking")
    {
      this->Stopped = true; // an attribute this check does not walk: VTK's reader judges the rest
      continue;
    }
    // VTK's reader knows no other keyword either: it would refuse the file too, down error
    // paths that leak what it read so far (and here the walk may have lost its place after a
    // binary section of the wrong size).
    error = "unknown keyword '" + Shown(words[0]) +
      "' (or the section before it has a wrong size)";
    return false;
  }
  if (!this->Stopped && this->DataSet == "unstructured_grid" && this->CellsDeclared > 0 &&
    !this->HasCellTypes)
  {
    error = "its CELLS section declares " +
      std::to_string(static_cast<std::uint64_t>(this->CellsDeclared)) +
      " cells, but no CELL_TYPES section follows (each cell needs a type)";
    return false;
  }
  return true;
}

}

bool PrecheckLegacyVTK(const std::string& path, std::string& error)
{
  std::string bytes;
  if (!ReadBytes(path, bytes, error))
  {
    return false;
  }
  LegacyWalker walker(bytes);
  return walker.Run(error);
}

// ---------------------------------------------------------------------------------------------
// VTP: the piece sizes, the headers of the binary data blocks and the cell offsets, against the
// file's size, before VTK's reader allocates what they declare.

namespace
{

// The value of attribute @p name in a tag's text; false when it has none.
bool TagAttribute(std::string_view tag, std::string_view name, std::string_view& value)
{
  for (size_t at = tag.find(name); at != std::string_view::npos; at = tag.find(name, at + 1))
  {
    if (at == 0 || !IsSpace(tag[at - 1]))
    {
      continue;
    }
    size_t p = at + name.size();
    while (p < tag.size() && IsSpace(tag[p]))
    {
      ++p;
    }
    if (p >= tag.size() || tag[p] != '=')
    {
      continue;
    }
    ++p;
    while (p < tag.size() && IsSpace(tag[p]))
    {
      ++p;
    }
    if (p >= tag.size() || (tag[p] != '"' && tag[p] != '\''))
    {
      continue;
    }
    const size_t close = tag.find(tag[p], p + 1);
    if (close == std::string_view::npos)
    {
      return false;
    }
    value = tag.substr(p + 1, close - p - 1);
    return true;
  }
  return false;
}

int Base64Digit(char c)
{
  if (c >= 'A' && c <= 'Z')
  {
    return c - 'A';
  }
  if (c >= 'a' && c <= 'z')
  {
    return c - 'a' + 26;
  }
  if (c >= '0' && c <= '9')
  {
    return c - '0' + 52;
  }
  return c == '+' ? 62 : c == '/' ? 63 : -1;
}

// Decodes the base64 characters @p text (groups of 4, '=' padding) into @p bytes; false on a
// character that is not base64.
bool DecodeBase64(std::string_view text, std::string& bytes)
{
  bytes.clear();
  bytes.reserve(text.size() / 4 * 3);
  for (size_t i = 0; i + 4 <= text.size(); i += 4)
  {
    int digits[4];
    int count = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (text[i + k] == '=')
      {
        break;
      }
      digits[k] = Base64Digit(text[i + k]);
      if (digits[k] < 0)
      {
        return false;
      }
      ++count;
    }
    if (count < 2)
    {
      return count == 0;
    }
    const std::uint32_t group = (std::uint32_t(digits[0]) << 18) |
      (std::uint32_t(digits[1]) << 12) | (count > 2 ? std::uint32_t(digits[2]) << 6 : 0) |
      (count > 3 ? std::uint32_t(digits[3]) : 0);
    bytes += static_cast<char>((group >> 16) & 0xff);
    if (count > 2)
    {
      bytes += static_cast<char>((group >> 8) & 0xff);
    }
    if (count > 3)
    {
      bytes += static_cast<char>(group & 0xff);
    }
    if (count < 4)
    {
      break;
    }
  }
  return true;
}

size_t XMLTypeSize(std::string_view type)
{
  static const std::pair<const char*, size_t> sizes[] = { { "Int8", 1 }, { "UInt8", 1 },
    { "Int16", 2 }, { "UInt16", 2 }, { "Int32", 4 }, { "UInt32", 4 }, { "Int64", 8 },
    { "UInt64", 8 }, { "Float32", 4 }, { "Float64", 8 } };
  for (const auto& entry : sizes)
  {
    if (type == entry.first)
    {
      return entry.second;
    }
  }
  return 0; // String, Bit and others: their sizes are not checked here
}

// One <DataArray> of a VTP, as far as the checks need it.
struct XMLArray
{
  std::string Name;
  std::string Section;    // Points, PointData, CellData, Verts, Lines, Strips, Polys, FieldData
  std::string Format;     // ascii, binary, appended
  size_t TypeSize = 0;    // 0: not a fixed-size number type
  std::uint64_t Offset = 0;
  std::string_view Text;  // inline data (ascii or base64)
  long double Values = -1; // the values it must hold (components times tuples), -1: not known
  long double Components = 1;
  size_t Piece = 0;
};

// The VTP's structure: its arrays and appended data, the header words' size and byte order.
class VTPCheck
{
public:
  explicit VTPCheck(const std::string& bytes)
    : Bytes(bytes)
  {
  }

  bool Run(std::string& error);

private:
  // A header word at @p raw (WordSize bytes, in the file's byte order).
  std::uint64_t Word(const char* raw) const
  {
    std::uint64_t value = 0;
    for (size_t i = 0; i < this->WordSize; ++i)
    {
      const size_t k = this->BigEndian ? i : this->WordSize - 1 - i;
      value = (value << 8) | static_cast<unsigned char>(raw[k]);
    }
    return value;
  }

  bool CheckArray(const XMLArray& array, std::string* decoded, std::string& error) const;

  const std::string& Bytes;
  size_t WordSize = 4;
  bool BigEndian = false;
  std::string Compressor;
  std::string_view Appended; // after the '_' of <AppendedData>
  bool AppendedBase64 = false;
  std::vector<XMLArray> Arrays;
  std::vector<std::pair<long double, long double>> Pieces; // points, cells
};

// The header of a binary array's data and, when @p decoded is given, its bytes (uncompressed).
bool VTPCheck::CheckArray(const XMLArray& array, std::string* decoded, std::string& error) const
{
  const std::string what = "the " + array.Section + " array '" + Shown(array.Name) + "'";
  std::string_view stored;
  bool base64 = true;
  if (array.Format == "binary")
  {
    stored = array.Text;
  }
  else
  {
    if (this->Appended.data() == nullptr)
    {
      error = what + " is appended, but the file has no <AppendedData>";
      return false;
    }
    if (array.Offset >= this->Appended.size())
    {
      error = what + " starts at offset " + std::to_string(array.Offset) +
        ", beyond the appended data (" + std::to_string(this->Appended.size()) + " bytes)";
      return false;
    }
    stored = this->Appended.substr(static_cast<size_t>(array.Offset));
    base64 = this->AppendedBase64;
  }
  // The header's words: 1 (the byte count) uncompressed; 3 then one per block compressed.
  const size_t w = this->WordSize;
  const bool compressed = !this->Compressor.empty();
  const size_t first = compressed ? 3 : 1;
  std::string header;
  size_t used = 0; // characters or bytes of the header
  auto take = [&](size_t words, std::string& out) -> bool
  {
    const size_t size = words * w;
    if (!base64)
    {
      if (stored.size() - used < size)
      {
        return false;
      }
      out.assign(stored.data() + used, size);
      used += size;
      return true;
    }
    const size_t chars = (size + 2) / 3 * 4;
    if (stored.size() - used < chars || !DecodeBase64(stored.substr(used, chars), out) ||
      out.size() < size)
    {
      return false;
    }
    used += compressed ? chars : 0; // uncompressed: header and data are one base64 stream
    return true;
  };
  if (!take(first, header))
  {
    error = "truncated: " + what + " ends inside the header of its binary data";
    return false;
  }
  const long double available =
    base64 ? static_cast<long double>(stored.size() - used) * 3 / 4 : stored.size() - used;
  if (!compressed)
  {
    const std::uint64_t size = this->Word(header.data());
    const long double held = base64 ? available - w : available;
    if (static_cast<long double>(size) > held + (base64 ? 3 : 0))
    {
      error = "truncated, or a count beyond the data: " + what + " declares " +
        std::to_string(size) + " bytes of data, but " +
        std::to_string(static_cast<std::uint64_t>(std::max<long double>(held, 0))) + " follow";
      return false;
    }
    if (decoded)
    {
      if (base64)
      {
        std::string all;
        DecodeBase64(stored.substr(0, std::min(stored.size(), (w + size + 2) / 3 * 4)), all);
        *decoded = all.substr(std::min(all.size(), w), static_cast<size_t>(size));
      }
      else
      {
        decoded->assign(stored.data() + w, static_cast<size_t>(size));
      }
    }
    return true;
  }
  const std::uint64_t blocks = this->Word(header.data());
  const std::uint64_t blockSize = this->Word(header.data() + w);
  const std::uint64_t lastSize = this->Word(header.data() + 2 * w);
  // The block sizes must fit in the file before they are read (VTK allocates them first).
  const long double headerBytes = static_cast<long double>(blocks) * w;
  if (headerBytes > (base64 ? available : static_cast<long double>(stored.size() - used)))
  {
    error = "a corrupt compression header: " + what + " declares " + std::to_string(blocks) +
      " compressed blocks, whose sizes alone need " +
      std::to_string(static_cast<std::uint64_t>(std::min<long double>(headerBytes, 1e19L))) +
      " bytes, more than the rest of the file";
    return false;
  }
  std::string sizes;
  if (!take(static_cast<size_t>(blocks), sizes))
  {
    error = "truncated: " + what + " ends inside its compression header";
    return false;
  }
  long double compressedTotal = 0;
  for (std::uint64_t b = 0; b < blocks; ++b)
  {
    compressedTotal += this->Word(sizes.data() + b * w);
  }
  const long double rest =
    base64 ? static_cast<long double>(stored.size() - used) * 3 / 4 : stored.size() - used;
  if (compressedTotal > rest + (base64 ? 3 : 0))
  {
    error = "truncated, or a corrupt compression header: " + what + " declares " +
      std::to_string(static_cast<std::uint64_t>(compressedTotal)) +
      " compressed bytes, but " + std::to_string(static_cast<std::uint64_t>(rest)) + " follow";
    return false;
  }
  // VTK divides by the block size and counts the last block as partial when its size is not 0.
  if (blocks > 0 && blockSize == 0)
  {
    error = "a corrupt compression header: " + what + " declares " + std::to_string(blocks) +
      " blocks of 0 bytes";
    return false;
  }
  if (blocks == 0 && lastSize != 0)
  {
    error = "a corrupt compression header: " + what + " declares no blocks but a last block of " +
      std::to_string(lastSize) + " bytes";
    return false;
  }
  if (lastSize > blockSize)
  {
    error = "a corrupt compression header: " + what + " declares a last block of " +
      std::to_string(lastSize) + " bytes, larger than its blocks of " + std::to_string(blockSize);
    return false;
  }
  const long double total = blocks == 0 ? 0
    : lastSize > 0 ? static_cast<long double>(blocks - 1) * blockSize + lastSize
                   : static_cast<long double>(blocks) * blockSize;
  // What the blocks inflate to: at most the array's declared size, or (not declared: the
  // connectivity) zlib's largest ratio, about 1032, over the compressed bytes.
  const long double declared =
    array.Values >= 0 && array.TypeSize > 0 ? array.Values * array.TypeSize : -1;
  const long double bound =
    declared >= 0 ? declared : 1032.0L * compressedTotal + 64.0L * (blocks + 1);
  // (The block size itself matters only for full blocks, which count in the total.)
  if (total > bound)
  {
    error = "a corrupt compression header: " + what + " declares " +
      std::to_string(blocks) + " blocks of " + std::to_string(blockSize) + " bytes (" +
      std::to_string(static_cast<std::uint64_t>(std::min<long double>(total, 1e19L))) +
      " in all), but " +
      (declared >= 0 ? "the array holds " + std::to_string(static_cast<std::uint64_t>(declared))
                     : "its " + std::to_string(static_cast<std::uint64_t>(compressedTotal)) +
            " compressed bytes inflate to at most " +
            std::to_string(static_cast<std::uint64_t>(bound))) +
      " bytes";
    return false;
  }
  if (decoded)
  {
    vtkSmartPointer<vtkDataCompressor> compressor;
    if (this->Compressor == "vtkZLibDataCompressor")
    {
      compressor = vtkSmartPointer<vtkZLibDataCompressor>::New();
    }
    else if (this->Compressor == "vtkLZ4DataCompressor")
    {
      compressor = vtkSmartPointer<vtkLZ4DataCompressor>::New();
    }
    else
    {
      compressor = vtkSmartPointer<vtkLZMADataCompressor>::New();
    }
    std::string data;
    if (base64)
    {
      const size_t chars = (static_cast<size_t>(compressedTotal) + 2) / 3 * 4;
      DecodeBase64(stored.substr(used, std::min(chars, stored.size() - used)), data);
    }
    else
    {
      data.assign(stored.data() + used,
        std::min(static_cast<size_t>(compressedTotal), stored.size() - used));
    }
    decoded->assign(static_cast<size_t>(total), '\0');
    size_t in = 0, out = 0;
    for (std::uint64_t b = 0; b < blocks; ++b)
    {
      const auto size = static_cast<size_t>(this->Word(sizes.data() + b * w));
      const size_t expect =
        b + 1 == blocks && lastSize > 0 ? static_cast<size_t>(lastSize) : static_cast<size_t>(blockSize);
      if (in + size > data.size() ||
        compressor->Uncompress(reinterpret_cast<const unsigned char*>(data.data() + in), size,
          reinterpret_cast<unsigned char*>(&(*decoded)[out]), expect) != expect)
      {
        error = "corrupt compressed data in " + what + " (block " + std::to_string(b) + ")";
        return false;
      }
      in += size;
      out += expect;
    }
  }
  return true;
}

bool VTPCheck::Run(std::string& error)
{
  const std::string& bytes = this->Bytes;
  const size_t file = bytes.find("<VTKFile");
  if (file == std::string::npos)
  {
    error = "not a VTK XML file: it has no <VTKFile> element";
    return false;
  }
  const size_t fileEnd = bytes.find('>', file);
  if (fileEnd == std::string::npos)
  {
    error = "truncated: the file ends inside its <VTKFile> tag";
    return false;
  }
  const std::string_view fileTag(bytes.data() + file, fileEnd - file);
  std::string_view value;
  if (!TagAttribute(fileTag, "type", value) || value != "PolyData")
  {
    error = "it is not VTK XML PolyData: its <VTKFile> has type=\"" + Shown(value) +
      "\" (a .vtp holds PolyData; polysmooth reads no other VTK XML type)";
    return false;
  }
  if (TagAttribute(fileTag, "header_type", value) && value != "UInt32" && value != "UInt64")
  {
    error = "bad <VTKFile>: header_type=\"" + Shown(value) + "\" (UInt32 or UInt64)";
    return false;
  }
  this->WordSize = value == "UInt64" ? 8 : 4;
  if (!TagAttribute(fileTag, "header_type", value))
  {
    this->WordSize = 4;
  }
  this->BigEndian = TagAttribute(fileTag, "byte_order", value) && value == "BigEndian";
  if (TagAttribute(fileTag, "compressor", value))
  {
    this->Compressor = std::string(value);
    if (this->Compressor != "vtkZLibDataCompressor" && this->Compressor != "vtkLZ4DataCompressor" &&
      this->Compressor != "vtkLZMADataCompressor")
    {
      error = "bad <VTKFile>: unknown compressor \"" + Shown(value) + "\"";
      return false;
    }
  }

  // The tags in order, up to the appended data (raw bytes, not XML).
  std::string section;
  bool sawPolyData = false;
  size_t position = fileEnd + 1;
  while (true)
  {
    const size_t open = bytes.find('<', position);
    if (open == std::string::npos)
    {
      break;
    }
    if (bytes.compare(open, 4, "<!--") == 0)
    {
      const size_t close = bytes.find("-->", open);
      position = close == std::string::npos ? bytes.size() : close + 3;
      continue;
    }
    const size_t close = bytes.find('>', open);
    if (close == std::string::npos)
    {
      error = "truncated: the file ends inside a tag";
      return false;
    }
    position = close + 1;
    const std::string_view tag(bytes.data() + open + 1, close - open - 1);
    const bool closing = !tag.empty() && tag[0] == '/';
    size_t nameEnd = closing ? 1 : 0;
    while (nameEnd < tag.size() && !IsSpace(tag[nameEnd]) && tag[nameEnd] != '/')
    {
      ++nameEnd;
    }
    const std::string name(tag.substr(closing ? 1 : 0, nameEnd - (closing ? 1 : 0)));
    if (name == "PolyData" && !closing)
    {
      sawPolyData = true;
    }
    if (name == "Piece" && !closing)
    {
      long double counts[2] = { 0, 0 };
      for (const char* key :
        { "NumberOfPoints", "NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys" })
      {
        if (!TagAttribute(tag, key, value))
        {
          continue;
        }
        std::uint64_t count = 0;
        if (!ParseCount(value, count))
        {
          error = "bad <Piece>: " + std::string(key) + "=\"" + Shown(value, 30) +
            "\" is not a count";
          return false;
        }
        counts[std::strcmp(key, "NumberOfPoints") == 0 ? 0 : 1] += count;
      }
      this->Pieces.emplace_back(counts[0], counts[1]);
    }
    else if (name == "Points" || name == "PointData" || name == "CellData" || name == "Verts" ||
      name == "Lines" || name == "Strips" || name == "Polys" || name == "FieldData")
    {
      section = closing || (!tag.empty() && tag.back() == '/') ? std::string() : name;
    }
    else if (name == "DataArray" && !closing)
    {
      XMLArray array;
      array.Section = section.empty() ? "unplaced" : section;
      array.Piece = this->Pieces.empty() ? 0 : this->Pieces.size() - 1;
      if (TagAttribute(tag, "Name", value))
      {
        array.Name = std::string(value);
      }
      array.Format = TagAttribute(tag, "format", value) ? std::string(value) : "ascii";
      array.TypeSize = TagAttribute(tag, "type", value) ? XMLTypeSize(value) : 0;
      long double components = 1, tuples = -1;
      for (const char* key : { "NumberOfComponents", "NumberOfTuples", "offset" })
      {
        if (!TagAttribute(tag, key, value))
        {
          continue;
        }
        std::uint64_t count = 0;
        if (!ParseCount(value, count))
        {
          error = "bad <DataArray>: its " + std::string(key) + " is not a count";
          return false;
        }
        if (std::strcmp(key, "offset") == 0)
        {
          array.Offset = count;
        }
        else if (std::strcmp(key, "NumberOfComponents") == 0)
        {
          components = count;
        }
        else
        {
          tuples = count;
        }
      }
      if (tuples < 0 && !this->Pieces.empty())
      {
        const auto& piece = this->Pieces.back();
        if (section == "Points" || section == "PointData")
        {
          tuples = piece.first;
        }
        else if (section == "CellData")
        {
          tuples = piece.second;
        }
      }
      array.Values = tuples >= 0 ? components * tuples : -1;
      array.Components = components;
      if (!tag.empty() && tag.back() != '/')
      {
        // Inline data: up to the next tag (an InformationKey may follow it), trimmed.
        const size_t next = bytes.find('<', position);
        size_t begin = position, end = next == std::string::npos ? bytes.size() : next;
        while (begin < end && IsSpace(bytes[begin]))
        {
          ++begin;
        }
        while (end > begin && IsSpace(bytes[end - 1]))
        {
          --end;
        }
        array.Text = std::string_view(bytes.data() + begin, end - begin);
      }
      if (array.Format != "ascii" && array.Format != "binary" && array.Format != "appended")
      {
        error = "bad <DataArray>: format=\"" + Shown(array.Format) + "\"";
        return false;
      }
      this->Arrays.push_back(array);
    }
    else if (name == "AppendedData" && !closing)
    {
      this->AppendedBase64 = !TagAttribute(tag, "encoding", value) || value != "raw";
      const size_t underscore = bytes.find('_', position);
      if (underscore == std::string::npos)
      {
        error = "bad <AppendedData>: no '_' before its data";
        return false;
      }
      size_t end = bytes.rfind("</AppendedData>");
      if (end == std::string::npos || end < underscore)
      {
        end = bytes.size();
      }
      this->Appended = std::string_view(bytes.data() + underscore + 1, end - underscore - 1);
      if (this->AppendedBase64)
      {
        while (!this->Appended.empty() && IsSpace(this->Appended.back()))
        {
          this->Appended.remove_suffix(1);
        }
      }
      break;
    }
  }
  if (!sawPolyData)
  {
    error = "it is not VTK XML PolyData: it has no <PolyData> element";
    return false;
  }

  // zlib inflates at most about 1032 to 1; each point needs at least 3 bytes, each cell 1.
  const long double budget =
    static_cast<long double>(bytes.size()) * (this->Compressor.empty() ? 1 : 1032);
  long double points = 0, cells = 0;
  for (const auto& piece : this->Pieces)
  {
    points += piece.first;
    cells += piece.second;
  }
  if (3 * points > budget || cells > budget)
  {
    error = "truncated, or counts beyond the data: it declares " +
      std::to_string(static_cast<std::uint64_t>(points)) + " points and " +
      std::to_string(static_cast<std::uint64_t>(cells)) + " cells in " +
      std::to_string(bytes.size()) + " bytes";
    return false;
  }
  // An array without a declared size holds at most a value per component for each point or
  // cell of all pieces (a connectivity: fewer than 1032 ids per byte, see the budget).
  const long double tuplesAtMost = std::max<long double>({ points, cells, 1 });
  for (const auto& array : this->Arrays)
  {
    const long double values =
      array.Values >= 0 ? array.Values : array.Components * tuplesAtMost;
    if (values > budget)
    {
      error = "truncated, or counts beyond the data: the " + array.Section + " array '" +
        Shown(array.Name) + "' declares " +
        std::to_string(static_cast<std::uint64_t>(std::min<long double>(values, 1e19L))) +
        " values (" +
        std::to_string(static_cast<std::uint64_t>(std::min<long double>(array.Components, 1e19L))) +
        " components) in " + std::to_string(bytes.size()) + " bytes";
      return false;
    }
  }

  // The binary headers; the offsets of each cell array (VTK sizes the connectivity by the last
  // one) non-decreasing and within the connectivity.
  for (size_t a = 0; a < this->Arrays.size(); ++a)
  {
    const XMLArray& array = this->Arrays[a];
    const bool cellArray = array.Section == "Verts" || array.Section == "Lines" ||
      array.Section == "Strips" || array.Section == "Polys";
    const bool offsets = cellArray && array.Name == "offsets";
    if (array.Format != "ascii" && !this->CheckArray(array, nullptr, error))
    {
      return false;
    }
    if (!offsets)
    {
      continue;
    }
    // Its connectivity's number of values.
    long double connectivity = -1;
    for (const auto& other : this->Arrays)
    {
      if (other.Piece != array.Piece || other.Section != array.Section ||
        other.Name != "connectivity")
      {
        continue;
      }
      if (other.Format == "ascii")
      {
        Tokens tokens(other.Text.data(), other.Text.size());
        std::string_view token;
        connectivity = 0;
        while (tokens.Next(token))
        {
          ++connectivity;
        }
      }
      else if (other.TypeSize > 0)
      {
        std::string data;
        if (!this->CheckArray(other, &data, error))
        {
          return false;
        }
        connectivity = static_cast<long double>(data.size() / other.TypeSize);
      }
    }
    std::vector<long double> values;
    if (array.Format == "ascii")
    {
      Tokens tokens(array.Text.data(), array.Text.size());
      std::string_view token;
      while (tokens.Next(token))
      {
        std::int64_t number = 0;
        if (!ParseInteger(token, number))
        {
          error = "the " + array.Section + " offsets hold '" + Shown(token) + "', not an integer";
          return false;
        }
        values.push_back(static_cast<long double>(number));
      }
    }
    else if (array.TypeSize == 4 || array.TypeSize == 8)
    {
      std::string data;
      if (!this->CheckArray(array, &data, error))
      {
        return false;
      }
      for (size_t i = 0; i + array.TypeSize <= data.size(); i += array.TypeSize)
      {
        std::uint64_t raw = 0;
        for (size_t k = 0; k < array.TypeSize; ++k)
        {
          const size_t at = this->BigEndian ? k : array.TypeSize - 1 - k;
          raw = (raw << 8) | static_cast<unsigned char>(data[i + at]);
        }
        const long double number = array.TypeSize == 4
          ? static_cast<long double>(static_cast<std::int32_t>(raw))
          : static_cast<long double>(static_cast<std::int64_t>(raw));
        values.push_back(number);
      }
    }
    long double previous = 0;
    for (size_t i = 0; i < values.size(); ++i)
    {
      if (values[i] < previous || (connectivity >= 0 && values[i] > connectivity))
      {
        error = "the " + array.Section + " offsets are corrupt: offset " + std::to_string(i) +
          " is " + std::to_string(static_cast<long long>(values[i])) +
          (values[i] < previous ? ", less than the one before"
                                : ", beyond the " +
                 std::to_string(static_cast<std::uint64_t>(connectivity)) +
                 " point ids of the connectivity");
        return false;
      }
      previous = values[i];
    }
  }
  return true;
}

}

bool PrecheckVTP(const std::string& path, std::string& error)
{
  std::string bytes;
  if (!ReadBytes(path, bytes, error))
  {
    return false;
  }
  VTPCheck check(bytes);
  return check.Run(error);
}

// ---------------------------------------------------------------------------------------------
// After reading: the dataset itself.

namespace
{

bool CheckPoints(vtkPoints* points, std::string& error)
{
  if (!points)
  {
    return true;
  }
  vtkDataArray* data = points->GetData();
  const vtkIdType count = points->GetNumberOfPoints();
  if (data->GetNumberOfComponents() != 3)
  {
    error = "its points have " + std::to_string(data->GetNumberOfComponents()) +
      " components instead of 3";
    return false;
  }
  for (vtkIdType p = 0; p < count; ++p)
  {
    double xyz[3];
    data->GetTuple(p, xyz);
    if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
    {
      error = "point " + std::to_string(p) + " has a coordinate that is not finite";
      return false;
    }
  }
  return true;
}

// p such that (p+1)(p+2)/2 == n (a triangle of order p), else -1.
int TriangleOrder(vtkIdType n)
{
  for (int p = 1; p < 1000; ++p)
  {
    const vtkIdType size = static_cast<vtkIdType>(p + 1) * (p + 2) / 2;
    if (size == n)
    {
      return p;
    }
    if (size > n)
    {
      break;
    }
  }
  return -1;
}

// Whether @p n is a size of the uniform-order cell sizes(p) = @p size (p = 1, 2, ...).
template <typename F>
bool IsOrderSize(vtkIdType n, F size)
{
  for (vtkIdType p = 1; p < 1000; ++p)
  {
    const vtkIdType s = size(p);
    if (s == n)
    {
      return true;
    }
    if (s > n)
    {
      break;
    }
  }
  return false;
}

// The class of a cell type, for messages (VTK 9.2's table names some higher-order types wrong).
std::string CellTypeName(int type)
{
  static const char* const higherOrder[] = { "vtkLagrangeCurve", "vtkLagrangeTriangle",
    "vtkLagrangeQuadrilateral", "vtkLagrangeTetra", "vtkLagrangeHexahedron", "vtkLagrangeWedge",
    "vtkLagrangePyramid", "vtkBezierCurve", "vtkBezierTriangle", "vtkBezierQuadrilateral",
    "vtkBezierTetra", "vtkBezierHexahedron", "vtkBezierWedge", "vtkBezierPyramid" };
  if (type >= VTK_LAGRANGE_CURVE && type <= VTK_BEZIER_PYRAMID)
  {
    return higherOrder[type - VTK_LAGRANGE_CURVE];
  }
  return vtkCellTypes::GetClassNameFromTypeId(type);
}

// CellSizeProblem's answer for a type without a size rule here: no surface is made of it.
const char* const UnsupportedType = "a cell type polysmooth reads";

// Empty when a cell of @p type may have @p size point ids (VTK's own sizes: every fixed-size
// type exactly its number, the variable ones their minimum and valid sizes), else what a cell
// of that type needs, for a message. @p degrees: the cell's orders from a HigherOrderDegrees
// array (Lagrange and Bezier cells), or nullptr for uniform orders.
std::string CellSizeProblem(int type, vtkIdType size, const double* degrees)
{
  auto exactly = [size](vtkIdType n)
  { return size == n ? std::string() : "exactly " + std::to_string(n) + " points"; };
  auto atLeast = [size](vtkIdType n)
  { return size >= n ? std::string() : "at least " + std::to_string(n) + " points"; };
  switch (type)
  {
    case VTK_EMPTY_CELL:
      return exactly(0);
    case VTK_VERTEX:
      return exactly(1);
    case VTK_POLY_VERTEX:
      return atLeast(1);
    case VTK_LINE:
      return exactly(2);
    case VTK_POLY_LINE:
      return atLeast(2);
    case VTK_TRIANGLE:
      return exactly(3);
    case VTK_TRIANGLE_STRIP:
    case VTK_POLYGON:
      return atLeast(3);
    case VTK_PIXEL:
    case VTK_QUAD:
    case VTK_TETRA:
      return exactly(4);
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
      return exactly(8);
    case VTK_WEDGE:
      return exactly(6);
    case VTK_PYRAMID:
      return exactly(5);
    case VTK_PENTAGONAL_PRISM:
      return exactly(10);
    case VTK_HEXAGONAL_PRISM:
      return exactly(12);
    case VTK_QUADRATIC_EDGE:
      return exactly(3);
    case VTK_QUADRATIC_TRIANGLE:
      return exactly(6);
    case VTK_QUADRATIC_QUAD:
      return exactly(8);
    case VTK_QUADRATIC_POLYGON:
      return size >= 6 && size % 2 == 0 ? std::string()
                                        : "an even number of points, at least 6 (corners, then "
                                          "mid-edge points)";
    case VTK_QUADRATIC_TETRA:
      return exactly(10);
    case VTK_QUADRATIC_HEXAHEDRON:
      return exactly(20);
    case VTK_QUADRATIC_WEDGE:
      return exactly(15);
    case VTK_QUADRATIC_PYRAMID:
      return exactly(13);
    case VTK_BIQUADRATIC_QUAD:
      return exactly(9);
    case VTK_TRIQUADRATIC_HEXAHEDRON:
      return exactly(27);
    case VTK_TRIQUADRATIC_PYRAMID:
      return exactly(19);
    case VTK_QUADRATIC_LINEAR_QUAD:
      return exactly(6);
    case VTK_QUADRATIC_LINEAR_WEDGE:
      return exactly(12);
    case VTK_BIQUADRATIC_QUADRATIC_WEDGE:
      return exactly(18);
    case VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON:
      return exactly(24);
    case VTK_BIQUADRATIC_TRIANGLE:
      return exactly(7);
    case VTK_CUBIC_LINE:
      return exactly(4);
    case VTK_CONVEX_POINT_SET:
      return atLeast(4);
    case VTK_LAGRANGE_CURVE:
    case VTK_BEZIER_CURVE:
      if (degrees)
      {
        return exactly(static_cast<vtkIdType>(degrees[0]) + 1);
      }
      return atLeast(2);
    case VTK_LAGRANGE_TRIANGLE:
    case VTK_BEZIER_TRIANGLE:
      if (degrees)
      {
        const auto p = static_cast<vtkIdType>(degrees[0]);
        return exactly((p + 1) * (p + 2) / 2);
      }
      return size == 7 || TriangleOrder(size) > 0
        ? std::string()
        : "(p+1)(p+2)/2 points for an order p of 1 or more (3, 6, 10, ...), or 7";
    case VTK_LAGRANGE_QUADRILATERAL:
    case VTK_BEZIER_QUADRILATERAL:
      if (degrees)
      {
        return exactly(
          (static_cast<vtkIdType>(degrees[0]) + 1) * (static_cast<vtkIdType>(degrees[1]) + 1));
      }
      return IsOrderSize(size, [](vtkIdType p) { return (p + 1) * (p + 1); })
        ? std::string()
        : "(p+1)^2 points for an order p of 1 or more (4, 9, 16, ...)";
    case VTK_LAGRANGE_TETRAHEDRON:
    case VTK_BEZIER_TETRAHEDRON:
      return size == 15 ||
          IsOrderSize(size, [](vtkIdType p) { return (p + 1) * (p + 2) * (p + 3) / 6; })
        ? std::string()
        : "(p+1)(p+2)(p+3)/6 points for an order p of 1 or more (4, 10, 20, ...), or 15";
    case VTK_LAGRANGE_HEXAHEDRON:
    case VTK_BEZIER_HEXAHEDRON:
      if (degrees)
      {
        return exactly((static_cast<vtkIdType>(degrees[0]) + 1) *
          (static_cast<vtkIdType>(degrees[1]) + 1) * (static_cast<vtkIdType>(degrees[2]) + 1));
      }
      return IsOrderSize(size, [](vtkIdType p) { return (p + 1) * (p + 1) * (p + 1); })
        ? std::string()
        : "(p+1)^3 points for an order p of 1 or more (8, 27, 64, ...)";
    case VTK_LAGRANGE_WEDGE:
    case VTK_BEZIER_WEDGE:
      return size == 21 ||
          IsOrderSize(size, [](vtkIdType p) { return (p + 1) * (p + 1) * (p + 2) / 2; })
        ? std::string()
        : "(p+1)^2(p+2)/2 points for an order p of 1 or more (6, 18, 40, ...), or 21";
    default:
      return UnsupportedType;
  }
}

// The degrees of cell @p cell from a HigherOrderDegrees array (3 whole values from 1 to 999),
// nullptr without one; false with @p error for a bad one.
bool CellDegrees(vtkDataArray* array, vtkIdType cell, double degrees[3], bool& has,
  std::string& error)
{
  has = false;
  if (!array)
  {
    return true;
  }
  if (array->GetNumberOfComponents() != 3 || cell >= array->GetNumberOfTuples())
  {
    error = "its HigherOrderDegrees cell array does not have 3 values for every cell";
    return false;
  }
  array->GetTuple(cell, degrees);
  for (int i = 0; i < 3; ++i)
  {
    if (!(degrees[i] >= 0 && degrees[i] <= 999) || degrees[i] != std::floor(degrees[i]))
    {
      error = "cell " + std::to_string(cell) + " has a HigherOrderDegrees value that is not a "
                                               "whole order from 0 to 999";
      return false;
    }
  }
  has = true;
  return true;
}

bool CheckCells(vtkCellArray* cells, vtkIdType points, vtkIdType minimum, const char* what,
  std::string& error, vtkUnsignedCharArray* types = nullptr, vtkDataArray* degreesArray = nullptr)
{
  if (!cells || cells->GetNumberOfCells() == 0)
  {
    return true;
  }
  if (!cells->IsValid())
  {
    error = std::string("its ") + what + " are malformed (offsets out of order or beyond the ids)";
    return false;
  }
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType cell = 0;
  auto iterator = vtk::TakeSmartPointer(cells->NewIterator());
  for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal();
       iterator->GoToNextCell(), ++cell)
  {
    iterator->GetCurrentCell(size, ids);
    if (types)
    {
      const int type = types->GetValue(cell);
      double degrees[3];
      bool hasDegrees = false;
      const bool higherOrder = type >= VTK_LAGRANGE_CURVE && type <= VTK_BEZIER_PYRAMID;
      if (higherOrder && !CellDegrees(degreesArray, cell, degrees, hasDegrees, error))
      {
        return false;
      }
      const std::string problem = CellSizeProblem(type, size, hasDegrees ? degrees : nullptr);
      if (!problem.empty() && problem != UnsupportedType)
      {
        error = "cell " + std::to_string(cell) + " is a " + CellTypeName(type) + " (type " +
          std::to_string(type) +
          ") with " + std::to_string(size) + " points; it needs " + problem;
        return false;
      }
    }
    else if (size < minimum)
    {
      error = std::string(what) + " " + std::to_string(cell) + " has " + std::to_string(size) +
        " points; it needs at least " + std::to_string(minimum);
      return false;
    }
    for (vtkIdType i = 0; i < size; ++i)
    {
      if (ids[i] < 0 || ids[i] >= points)
      {
        error = std::string(what) + " " + std::to_string(cell) + " refers to point " +
          std::to_string(ids[i]) + ", but there are " + std::to_string(points) + " points";
        return false;
      }
    }
  }
  return true;
}

// Every point data array has a value for each point, every cell data array one for each cell
// (VTK's filters copy them by point and cell id, without checking).
bool CheckAttributes(vtkDataSet* data, std::string& error)
{
  const struct
  {
    vtkDataSetAttributes* Attributes;
    vtkIdType Count;
    const char* What;
  } groups[] = { { data->GetPointData(), data->GetNumberOfPoints(), "point" },
    { data->GetCellData(), data->GetNumberOfCells(), "cell" } };
  for (const auto& group : groups)
  {
    for (int a = 0; group.Attributes && a < group.Attributes->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = group.Attributes->GetAbstractArray(a);
      if (array && array->GetNumberOfTuples() < group.Count)
      {
        const char* name = array->GetName();
        error = std::string("its ") + group.What + " data array '" +
          Shown(name ? name : "(unnamed)") + "' has " + std::to_string(array->GetNumberOfTuples()) +
          " values, but there are " + std::to_string(group.Count) + " " + group.What + "s";
        return false;
      }
    }
  }
  return true;
}

std::string Dimensions(const int dimensions[3])
{
  return "DIMENSIONS " + std::to_string(dimensions[0]) + " " + std::to_string(dimensions[1]) +
    " " + std::to_string(dimensions[2]);
}

bool CheckFiniteValues(vtkDataArray* array, const char* what, std::string& error)
{
  for (vtkIdType i = 0; array && i < array->GetNumberOfValues(); ++i)
  {
    if (!std::isfinite(array->GetComponent(i / array->GetNumberOfComponents(),
          static_cast<int>(i % array->GetNumberOfComponents()))))
    {
      error = std::string(what) + " value " + std::to_string(i) + " is not finite";
      return false;
    }
  }
  return true;
}

// The implicit grids: their points or coordinates against their DIMENSIONS.
bool CheckGrid(vtkDataSet* data, std::string& error)
{
  if (auto* grid = vtkStructuredGrid::SafeDownCast(data))
  {
    int dimensions[3];
    grid->GetDimensions(dimensions);
    const long double declared = static_cast<long double>(dimensions[0]) * dimensions[1] *
      dimensions[2];
    const vtkIdType points = grid->GetPoints() ? grid->GetPoints()->GetNumberOfPoints() : 0;
    if (dimensions[0] < 0 || dimensions[1] < 0 || dimensions[2] < 0 ||
      declared != static_cast<long double>(points))
    {
      error = "its " + Dimensions(dimensions) + " declare " +
        std::to_string(static_cast<long long>(declared)) + " points, but it has " +
        std::to_string(points);
      return false;
    }
    return true;
  }
  if (auto* grid = vtkRectilinearGrid::SafeDownCast(data))
  {
    int dimensions[3];
    grid->GetDimensions(dimensions);
    vtkDataArray* coordinates[3] = { grid->GetXCoordinates(), grid->GetYCoordinates(),
      grid->GetZCoordinates() };
    const char* names[3] = { "X_COORDINATES", "Y_COORDINATES", "Z_COORDINATES" };
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType count = coordinates[i] ? coordinates[i]->GetNumberOfValues() : 0;
      if (dimensions[i] < 0 || count != dimensions[i] ||
        (coordinates[i] && coordinates[i]->GetNumberOfComponents() != 1))
      {
        error = "its " + Dimensions(dimensions) + " declare " + std::to_string(dimensions[i]) +
          " " + names[i] + ", but it has " + std::to_string(count);
        return false;
      }
      if (!CheckFiniteValues(coordinates[i], names[i], error))
      {
        return false;
      }
    }
    return true;
  }
  if (auto* image = vtkImageData::SafeDownCast(data))
  {
    const double* origin = image->GetOrigin();
    const double* spacing = image->GetSpacing();
    for (int i = 0; i < 3; ++i)
    {
      if (!std::isfinite(origin[i]) || !std::isfinite(spacing[i]))
      {
        error = "its ORIGIN or SPACING has a value that is not finite (its points would not be)";
        return false;
      }
    }
  }
  return true;
}

}

bool ValidateDataSet(vtkDataSet* data, std::string& error)
{
  auto* pointSet = vtkPointSet::SafeDownCast(data);
  if (pointSet && !CheckPoints(pointSet->GetPoints(), error))
  {
    return false;
  }
  if (!CheckGrid(data, error))
  {
    return false;
  }
  const vtkIdType points = data->GetNumberOfPoints();
  if (auto* mesh = vtkPolyData::SafeDownCast(data))
  {
    return CheckCells(mesh->GetVerts(), points, 1, "vertex cell", error) &&
      CheckCells(mesh->GetLines(), points, 2, "line", error) &&
      CheckCells(mesh->GetPolys(), points, 3, "polygon", error) &&
      CheckCells(mesh->GetStrips(), points, 3, "triangle strip", error) &&
      CheckAttributes(data, error);
  }
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(data))
  {
    vtkCellArray* cells = grid->GetCells();
    vtkUnsignedCharArray* types = grid->GetCellTypesArray();
    const vtkIdType cellCount = cells ? cells->GetNumberOfCells() : 0;
    if (cellCount > 0 && (!types || types->GetNumberOfTuples() != cellCount))
    {
      error = "it has " + std::to_string(cellCount) + " cells but " +
        std::to_string(types ? types->GetNumberOfTuples() : 0) +
        " cell types (CELL_TYPES must give one type for each cell)";
      return false;
    }
    for (vtkIdType c = 0; types && c < types->GetNumberOfTuples(); ++c)
    {
      const int type = types->GetValue(c);
      if (type == VTK_POLYHEDRON)
      {
        return true; // a volume cell: refused as not a surface, before its faces are used
      }
      if (type < 0 || type >= VTK_NUMBER_OF_CELL_TYPES ||
        std::strcmp(vtkCellTypes::GetClassNameFromTypeId(type), "UnknownClass") == 0)
      {
        error = "cell " + std::to_string(c) + " has the unknown cell type " + std::to_string(type);
        return false;
      }
      // A type without a size rule here is refused, except the two higher-order pyramids:
      // volume cells, refused as not a surface without being touched. (VTK itself reports
      // some of the others, the parametric types, as unsupported when it meets them.)
      if (CellSizeProblem(type, 0, nullptr) == UnsupportedType && type != VTK_LAGRANGE_PYRAMID &&
        type != VTK_BEZIER_PYRAMID)
      {
        error = "cell " + std::to_string(c) + " has the cell type " + std::to_string(type) + " (" +
          CellTypeName(type) +
          "), which polysmooth does not read: only linear, quadratic, cubic, Lagrange and "
          "Bezier cells";
        return false;
      }
    }
    return CheckCells(cells, points, 1, "cell", error, types,
             grid->GetCellData()->GetHigherOrderDegrees()) &&
      CheckAttributes(data, error);
  }
  return CheckAttributes(data, error);
}

}
