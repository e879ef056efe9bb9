// SPDX-License-Identifier: BSD-3-Clause
// The block counts of compressed XML arrays: VTK's parser sizes an array's block list from the
// first word of its header before reading it, so a count more than the file can hold is refused
// before VTK reads (CheckDeclaredCounts), in every place binary data can be.
#include "DeclaredCounts.h"
#include "InputError.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

namespace
{

using tableshade::mesh::CheckDeclaredCounts;
using tableshade::mesh::InputError;

struct Header
{
  int wordSize = 4;
  bool bigEndian = false;
};

std::string Word(std::uint64_t value, const Header& header)
{
  std::string bytes;
  for (int k = 0; k < header.wordSize; ++k)
  {
    const int shift = 8 * (header.bigEndian ? header.wordSize - 1 - k : k);
    bytes += static_cast<char>(value >> shift & 0xFFu);
  }
  return bytes;
}

// A compressed array's header: `blocks` blocks of 32768 bytes, the last of 100, each 60 bytes
// compressed (at most 4 listed), and that much data after it.
std::string BlockHeader(std::uint64_t blocks, const Header& header)
{
  std::string bytes = Word(blocks, header) + Word(32768, header) + Word(100, header);
  for (std::uint64_t k = 0; k < blocks && k < 4; ++k)
  {
    bytes += Word(60, header);
  }
  return bytes + std::string(60 * (blocks < 4 ? blocks : 4), 'x');
}

std::string Base64(const std::string& bytes)
{
  static const char* const alphabet =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  for (std::size_t at = 0; at < bytes.size(); at += 3)
  {
    std::uint32_t bits = 0;
    for (std::size_t k = at; k < at + 3; ++k)
    {
      bits = bits << 8 | (k < bytes.size() ? static_cast<unsigned char>(bytes[k]) : 0u);
    }
    const std::size_t kept = bytes.size() - at >= 3 ? 4 : bytes.size() - at + 1;
    for (std::size_t k = 0; k < 4; ++k)
    {
      text += k < kept ? alphabet[bits >> (18 - 6 * k) & 0x3Fu] : '=';
    }
  }
  return text;
}

std::string Root(const Header& header, bool compressed)
{
  return std::string("<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"") +
    (header.bigEndian ? "BigEndian" : "LittleEndian") + "\" header_type=\"" +
    (header.wordSize == 8 ? "UInt64" : "UInt32") + "\"" +
    (compressed ? " compressor=\"vtkZLibDataCompressor\"" : "") + ">\n";
}

// A .vtp of one point, whose one array is `array` (a DataArray element, its data inline or at
// offset 0 of `appended`); `encoding` names the appended data's, empty for none.
std::string PolyDataFile(const std::string& root, const std::string& array,
  const std::string& encoding, const std::string& appended, const char* separator = "\n")
{
  std::string text = root + "<PolyData><Piece NumberOfPoints=\"1\" NumberOfPolys=\"0\">" +
    separator + "<Points>" + array + "</Points></Piece></PolyData>" + separator;
  if (!encoding.empty())
  {
    text += "<AppendedData encoding=\"" + encoding + "\">\n   _" + appended + "\n</AppendedData>\n";
  }
  return text + "</VTKFile>\n";
}

std::string AppendedArray()
{
  return "<DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\" "
         "format=\"appended\" offset=\"0\"/>";
}

std::string InlineArray(const std::string& base64)
{
  return "<DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\" "
         "format=\"binary\">\n        " +
    base64 + "\n</DataArray>";
}

// What CheckDeclaredCounts says of `contents`: empty where it lets the file through.
std::string Verdict(const std::string& contents)
{
  // One file a test: CTest runs the tests as processes side by side.
  const std::string path = testing::TempDir() + "declared_counts_" +
    testing::UnitTest::GetInstance()->current_test_info()->name() + ".vtp";
  std::ofstream(path, std::ios::binary) << contents;
  try
  {
    CheckDeclaredCounts(path, true);
  }
  catch (const InputError& error)
  {
    std::remove(path.c_str());
    return error.what();
  }
  std::remove(path.c_str());
  return "";
}

const Header Little32{ 4, false };
const Header Big64{ 8, true };
constexpr std::uint64_t Huge = 4294967295u;

TEST(DeclaredCounts, RawAppendedBlockCountsMustFitTheFile)
{
  for (const Header& header : { Little32, Big64 })
  {
    const std::string root = Root(header, true);
    EXPECT_EQ(Verdict(PolyDataFile(root, AppendedArray(), "raw", BlockHeader(1, header))), "");
    EXPECT_EQ(Verdict(PolyDataFile(root, AppendedArray(), "raw", BlockHeader(3, header))), "");
    const std::string verdict =
      Verdict(PolyDataFile(root, AppendedArray(), "raw", BlockHeader(Huge, header)));
    EXPECT_NE(verdict.find("its array 'Points' declares 4294967295 compressed blocks, more than"),
      std::string::npos)
      << verdict;
  }
}

TEST(DeclaredCounts, Base64BlockCountsMustFitTheirText)
{
  for (const Header& header : { Little32, Big64 })
  {
    const std::string root = Root(header, true);
    EXPECT_EQ(Verdict(PolyDataFile(root, InlineArray(Base64(BlockHeader(2, header))), "", "")), "");
    EXPECT_NE(
      Verdict(PolyDataFile(root, InlineArray(Base64(BlockHeader(Huge, header))), "", "")), "");
    EXPECT_EQ(
      Verdict(PolyDataFile(root, AppendedArray(), "base64", Base64(BlockHeader(2, header)))), "");
    EXPECT_NE(
      Verdict(PolyDataFile(root, AppendedArray(), "base64", Base64(BlockHeader(Huge, header)))),
      "");
  }
}

// A block count just past what the data after the header holds is refused, one just within it
// is not: the bound is the header's own size, 3 + blocks words.
TEST(DeclaredCounts, TheBoundIsTheHeadersSize)
{
  const std::string root = Root(Little32, true);
  const std::string start = PolyDataFile(root, AppendedArray(), "raw", "");
  const std::size_t after = start.size() - start.rfind('_') - 1; // the bytes after '_'
  const std::size_t fits = 100 / 4;                              // 100 bytes of padding: 25 words
  const auto file = [&](std::uint64_t blocks)
  {
    return PolyDataFile(
      root, AppendedArray(), "raw", Word(blocks, Little32) + std::string(96, 'x'));
  };
  EXPECT_EQ(Verdict(file(fits - 3 + after / 4)), "");
  EXPECT_NE(Verdict(file(fits - 3 + after / 4 + 1)), "");
}

// Without a compressor an array's header is its byte count, which VTK reads no further than
// the array's declared size: it is not a block count.
TEST(DeclaredCounts, UncompressedHeadersAreNotBlockCounts)
{
  const std::string root = Root(Little32, false);
  EXPECT_EQ(Verdict(PolyDataFile(root, AppendedArray(), "raw", Word(Huge, Little32))), "");
}

// Attribute values may hold '>' (VTK's writer leaves it unescaped in an array's name) and
// attributes may follow any white space: the check reads such tags as VTK's parser does.
TEST(DeclaredCounts, TagsAreReadAsXmlReadsThem)
{
  const std::string root = Root(Little32, true);
  const std::string huge = BlockHeader(Huge, Little32);
  std::string named = AppendedArray();
  named.replace(named.find("Name=\"Points\""), 13, "Name=\"N>x\"");
  std::string tabbed = AppendedArray();
  tabbed.replace(tabbed.find(" format="), 1, "\t\n");
  const std::string verdict = Verdict(PolyDataFile(root, named, "raw", huge));
  EXPECT_NE(verdict.find("its array 'N>x' declares 4294967295"), std::string::npos) << verdict;
  EXPECT_NE(Verdict(PolyDataFile(root, tabbed, "raw", huge)), "");
  EXPECT_EQ(Verdict(PolyDataFile(root, named, "raw", BlockHeader(1, Little32))), "");
}

// Declared counts against the file's size, per compressor: a bit array packs 8 values a byte,
// which zlib compresses up to 1032:1 and LZMA about 7000:1 (a review's valid .vti files of
// constant bits had been refused at 1100:1).
TEST(DeclaredCounts, DeclaredPointsMayReachTheirCompressorsRatio)
{
  const auto verdict = [](const char* compressor, double perByte)
  {
    std::string text =
      PolyDataFile(Root(Little32, true), AppendedArray(), "raw", BlockHeader(1, Little32));
    text.replace(text.find("vtkZLibDataCompressor"), 21, compressor);
    const double size = static_cast<double>(text.size()) + 12.0; // the count's digits
    const std::string count = std::to_string(static_cast<long long>(perByte * size));
    text.replace(text.find("NumberOfPoints=\"1\""), 18, "NumberOfPoints=\"" + count + "\"");
    return Verdict(text);
  };
  EXPECT_EQ(verdict("vtkZLibDataCompressor", 0.9 * 8320), "");
  EXPECT_NE(verdict("vtkZLibDataCompressor", 1.1 * 8320), "");
  EXPECT_EQ(verdict("vtkLZMADataCompressor", 0.9 * 60000), "");
  EXPECT_NE(verdict("vtkLZMADataCompressor", 1.1 * 60000), "");
}

// A file on one line, the appended data's tag included, is checked as well.
TEST(DeclaredCounts, OneLineFilesAreChecked)
{
  const std::string root = Root(Little32, true);
  std::string oneLine = PolyDataFile(root, AppendedArray(), "raw", BlockHeader(Huge, Little32), "");
  for (char& c : oneLine)
  {
    c = c == '\n' ? ' ' : c;
  }
  EXPECT_NE(Verdict(oneLine), "");
}

} // namespace
