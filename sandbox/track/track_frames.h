#pragma once
// Frames for the tracker: a directory of PNG images (sorted by name, e.g. frame_000000.png …, as
// `sandbox run` writes them) or a video file decoded by ffmpeg into 8-bit grey through a pipe
// (`ffmpeg -i VIDEO -f rawvideo -pix_fmt gray -`), its size from ffprobe. The clip is read twice: once
// for the background model, once for detection, so that it never has to fit in memory.
#include <memory>
#include <string>
#include <vector>

#include "sandbox/core/subprocess.h"
#include "sandbox/track/gray_frame.h"

namespace rasp {

class FrameSource {
public:
    /// A directory → its *.png files; anything else → a video file. Throws InputError if the path does
    /// not exist, a directory has no PNG, or ffprobe cannot read the video's size.
    explicit FrameSource(const std::string& path);
    ~FrameSource();
    FrameSource(const FrameSource&) = delete;
    FrameSource& operator=(const FrameSource&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }
    bool isVideo() const { return png_.empty(); }
    /// The next frame, or false at the end. Throws InputError on a PNG of another size, a truncated video
    /// frame, or ffmpeg failing (with its exit status).
    bool next(GrayFrame& f);
    /// Back to the first frame.
    void rewind();
    /// Frames returned since the last rewind.
    int index() const { return index_; }

private:
    void closePipe();
    std::string path_;
    std::vector<std::string> png_;
    std::unique_ptr<ProcessPipe> pipe_;  ///< ffmpeg decoding the video, while one is being read
    int width_ = 0, height_ = 0;
    int index_ = 0;
};

}  // namespace rasp
