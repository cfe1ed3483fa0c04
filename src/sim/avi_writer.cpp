#include "human_friendly_robot/sim/avi_writer.h"

#include <cmath>

namespace hfr::sim {

namespace {

// Little-endian helpers: the whole RIFF format is little-endian.
void u32(std::vector<unsigned char>& b, uint32_t v)
{
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<unsigned char>(v >> (8 * i)));
}
void u16(std::vector<unsigned char>& b, uint16_t v)
{
  b.push_back(static_cast<unsigned char>(v));
  b.push_back(static_cast<unsigned char>(v >> 8));
}
void fourcc(std::vector<unsigned char>& b, const char* c) { b.insert(b.end(), c, c + 4); }

constexpr uint32_t AVIF_HASINDEX = 0x10;
constexpr uint32_t AVIIF_KEYFRAME = 0x10;
// The AVI 1.0 format addresses with 32 bits; stay well below.
constexpr uint64_t MAX_FILE_BYTES = 0x7f000000;

}  // namespace

AviWriter::~AviWriter() { close(); }

bool AviWriter::open(const std::string& file, int width, int height, double fps)
{
  close();
  if (width < 1 || width > 65535 || height < 1 || height > 65535 || !(fps > 0.0 && fps <= 1000.0)) return false;
  file_ = std::fopen(file.c_str(), "wb");
  if (!file_) return false;
  index_.clear();
  max_frame_bytes_ = 0;
  const uint32_t w = static_cast<uint32_t>(width), h = static_cast<uint32_t>(height);
  // Rate as a rational: 1000 * fps / 1000 keeps fractional rates.
  const uint32_t scale = 1000, rate = static_cast<uint32_t>(std::lround(fps * scale));

  std::vector<unsigned char> b;
  fourcc(b, "RIFF");
  u32(b, 0);  // patched in close()
  fourcc(b, "AVI ");
  fourcc(b, "LIST");
  u32(b, 4 + 8 + 56 + 8 + 4 + 8 + 56 + 8 + 40);  // hdrl: 'hdrl' avih LIST(strl: strh strf)
  fourcc(b, "hdrl");
  fourcc(b, "avih");
  u32(b, 56);
  u32(b, static_cast<uint32_t>(std::lround(1e6 / fps)));  // dwMicroSecPerFrame
  u32(b, 0);                                              // dwMaxBytesPerSec
  u32(b, 0);                                              // dwPaddingGranularity
  u32(b, AVIF_HASINDEX);                                  // dwFlags
  avih_frames_pos_ = static_cast<long>(b.size());
  u32(b, 0);  // dwTotalFrames
  u32(b, 0);  // dwInitialFrames
  u32(b, 1);  // dwStreams
  avih_buffer_pos_ = static_cast<long>(b.size());
  u32(b, 0);  // dwSuggestedBufferSize
  u32(b, w);
  u32(b, h);
  for (int i = 0; i < 4; ++i) u32(b, 0);  // dwReserved
  fourcc(b, "LIST");
  u32(b, 4 + 8 + 56 + 8 + 40);
  fourcc(b, "strl");
  fourcc(b, "strh");
  u32(b, 56);
  fourcc(b, "vids");
  fourcc(b, "MJPG");
  u32(b, 0);  // dwFlags
  u16(b, 0);  // wPriority
  u16(b, 0);  // wLanguage
  u32(b, 0);  // dwInitialFrames
  u32(b, scale);
  u32(b, rate);
  u32(b, 0);  // dwStart
  strh_length_pos_ = static_cast<long>(b.size());
  u32(b, 0);  // dwLength
  strh_buffer_pos_ = static_cast<long>(b.size());
  u32(b, 0);           // dwSuggestedBufferSize
  u32(b, 0xffffffff);  // dwQuality: default
  u32(b, 0);           // dwSampleSize
  u16(b, 0);           // rcFrame
  u16(b, 0);
  u16(b, static_cast<uint16_t>(w));
  u16(b, static_cast<uint16_t>(h));
  fourcc(b, "strf");
  u32(b, 40);  // BITMAPINFOHEADER
  u32(b, 40);
  u32(b, w);
  u32(b, h);
  u16(b, 1);   // biPlanes
  u16(b, 24);  // biBitCount
  fourcc(b, "MJPG");
  u32(b, w * h * 3);  // biSizeImage
  for (int i = 0; i < 4; ++i) u32(b, 0);
  fourcc(b, "LIST");
  u32(b, 0);  // movi size, patched in close()
  movi_fourcc_pos_ = static_cast<long>(b.size());
  fourcc(b, "movi");
  if (std::fwrite(b.data(), 1, b.size(), file_) != b.size())
  {
    std::fclose(file_);
    file_ = nullptr;
    return false;
  }
  return true;
}

bool AviWriter::write(const std::vector<unsigned char>& jpeg)
{
  if (!file_ || jpeg.empty()) return false;
  const long pos = std::ftell(file_);
  const uint64_t end = static_cast<uint64_t>(pos) + 8 + jpeg.size() + 1 + 16 * (index_.size() + 1) + 8;
  if (pos < 0 || end > MAX_FILE_BYTES || jpeg.size() > MAX_FILE_BYTES)
  {
    close();
    return false;
  }
  const uint32_t size = static_cast<uint32_t>(jpeg.size());
  std::vector<unsigned char> head;
  fourcc(head, "00dc");
  u32(head, size);
  bool ok = std::fwrite(head.data(), 1, head.size(), file_) == head.size() &&
            std::fwrite(jpeg.data(), 1, jpeg.size(), file_) == jpeg.size();
  if (ok && (size & 1)) ok = std::fputc(0, file_) != EOF;  // chunks are word aligned
  if (!ok)
  {
    close();
    return false;
  }
  index_.push_back({static_cast<uint32_t>(pos - movi_fourcc_pos_), size});
  if (size > max_frame_bytes_) max_frame_bytes_ = size;
  return true;
}

bool AviWriter::putU32At(long pos, uint32_t v)
{
  std::vector<unsigned char> b;
  u32(b, v);
  return std::fseek(file_, pos, SEEK_SET) == 0 && std::fwrite(b.data(), 1, 4, file_) == 4;
}

bool AviWriter::close()
{
  if (!file_) return false;
  const long movi_end = std::ftell(file_);
  std::vector<unsigned char> b;
  fourcc(b, "idx1");
  u32(b, static_cast<uint32_t>(16 * index_.size()));
  for (const Entry& e : index_)
  {
    fourcc(b, "00dc");
    u32(b, AVIIF_KEYFRAME);
    u32(b, e.offset);
    u32(b, e.size);
  }
  bool ok = movi_end > 0 && std::fwrite(b.data(), 1, b.size(), file_) == b.size();
  const long file_end = std::ftell(file_);
  const uint32_t frames = static_cast<uint32_t>(index_.size());
  ok = ok && file_end > 0 && putU32At(4, static_cast<uint32_t>(file_end - 8)) &&
       putU32At(movi_fourcc_pos_ - 4, static_cast<uint32_t>(movi_end - movi_fourcc_pos_)) &&
       putU32At(avih_frames_pos_, frames) && putU32At(avih_buffer_pos_, max_frame_bytes_) &&
       putU32At(strh_length_pos_, frames) && putU32At(strh_buffer_pos_, max_frame_bytes_);
  ok = std::fclose(file_) == 0 && ok;
  file_ = nullptr;
  return ok;
}

}  // namespace hfr::sim
