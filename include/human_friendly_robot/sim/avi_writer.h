/// @file avi_writer.h
/// A Motion-JPEG .avi container (RIFF AVI 1.0 with an idx1 index) for frames
/// that are already JPEG-encoded. The renderer encodes with libjpeg through
/// cv::imencode (0.4-0.55 ms for a 424 x 324 frame here, against 1.7 ms in
/// cv::VideoWriter's own MJPG encoder) and hands the bytes here. Plain C++:
/// no OpenCV.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace hfr::sim {

class AviWriter
{
public:
  AviWriter() = default;
  ~AviWriter();
  AviWriter(const AviWriter&) = delete;
  AviWriter& operator=(const AviWriter&) = delete;

  /// Creates @p file for @p width x @p height [px] frames at @p fps frames per
  /// second. @return false (and nothing open) if the file cannot be written or
  /// the values are out of range (sizes 1..65535, fps in (0, 1000]).
  bool open(const std::string& file, int width, int height, double fps);
  /// Appends one JPEG image of the opened size. @return false if no file is
  /// open, @p jpeg is empty or writing failed (the file is then closed).
  bool write(const std::vector<unsigned char>& jpeg);
  /// Writes the index and the final sizes; the file is complete afterwards.
  /// @return false if that failed. Called by the destructor.
  bool close();
  bool isOpen() const { return file_ != nullptr; }
  /// Frames written since open().
  uint32_t frames() const { return static_cast<uint32_t>(index_.size()); }

private:
  struct Entry
  {
    uint32_t offset;  ///< of the chunk header, from the 'movi' fourcc
    uint32_t size;    ///< of the chunk data
  };

  bool putU32At(long pos, uint32_t v);

  std::FILE* file_ = nullptr;
  std::vector<Entry> index_;
  uint32_t max_frame_bytes_ = 0;
  long movi_fourcc_pos_ = 0;  // position of "movi"
  long avih_frames_pos_ = 0;  // MainAVIHeader::dwTotalFrames
  long avih_buffer_pos_ = 0;  // MainAVIHeader::dwSuggestedBufferSize
  long strh_length_pos_ = 0;  // AVIStreamHeader::dwLength
  long strh_buffer_pos_ = 0;  // AVIStreamHeader::dwSuggestedBufferSize
};

}  // namespace hfr::sim
