#include "sandbox/track/track_frames.h"

#include <algorithm>
#include <filesystem>

#include "sandbox/core/errors.h"

namespace rasp {

namespace fs = std::filesystem;

FrameSource::FrameSource(const std::string& path) : path_(path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError("track: '" + path + "' does not exist (expected a video or a directory of PNG frames)");
    if (fs::is_directory(path, ec)) {
        for (const auto& e : fs::directory_iterator(path))
            if (e.is_regular_file() && e.path().extension() == ".png") png_.push_back(e.path().string());
        std::sort(png_.begin(), png_.end());
        if (png_.empty()) throw InputError("track: directory '" + path + "' has no .png frames");
        const GrayFrame f = readPngGray(png_[0]);
        width_ = f.width;
        height_ = f.height;
        return;
    }
    std::string out;
    ExitStatus status;
    try {
        // Its error messages come through the same pipe, for the exception below.
        ProcessPipe p({"ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries", "stream=width,height", "-of",
                       "csv=p=0", path},
                      ProcessPipe::Mode::ReadStdout, /*mergeStderr=*/true);
        out = p.readAll();
        status = p.close();
    } catch (const SubprocessError& e) {
        throw InputError("track: cannot run ffprobe for '" + path + "': " + e.what());
    }
    if (!status.ok() || std::sscanf(out.c_str(), "%d,%d", &width_, &height_) != 2 || width_ < 1 || height_ < 1)
        throw InputError("track: ffprobe cannot read the size of video '" + path + "' (expected a video file): " +
                         (status.ok() ? std::string() : describeExit("ffprobe", status) + ": ") + out);
}

FrameSource::~FrameSource() {
    if (pipe_) pipe_->close();  // stopped early (an exception, or not read to the end): no complaint
}

void FrameSource::closePipe() {
    if (!pipe_) return;
    const ExitStatus status = pipe_->close();
    pipe_.reset();
    if (!status.ok())
        throw InputError("track: ffmpeg failed decoding '" + path_ + "' (" + describeExit("ffmpeg", status) + ")");
}

bool FrameSource::next(GrayFrame& f) {
    if (!isVideo()) {
        if (index_ >= int(png_.size())) return false;
        f = readPngGray(png_[size_t(index_)]);
        if (f.width != width_ || f.height != height_)
            throw InputError("track: '" + png_[size_t(index_)] + "' is " + std::to_string(f.width) + " x " +
                             std::to_string(f.height) + " px, the first frame " + std::to_string(width_) + " x " +
                             std::to_string(height_) + " px");
        ++index_;
        return true;
    }
    if (!pipe_) {
        if (index_ > 0) return false;  // already at the end
        try {
            pipe_ = std::make_unique<ProcessPipe>(
                std::vector<std::string>{"ffmpeg", "-v", "error", "-nostdin", "-i", path_, "-f", "rawvideo", "-pix_fmt",
                                         "gray", "-"},
                ProcessPipe::Mode::ReadStdout);
        } catch (const SubprocessError& e) {
            throw InputError("track: cannot run ffmpeg for '" + path_ + "': " + e.what());
        }
    }
    f.width = width_;
    f.height = height_;
    f.pixels.resize(size_t(width_) * height_);
    const size_t got = pipe_->read(f.pixels.data(), f.pixels.size());
    if (got == 0) {
        closePipe();
        if (index_ == 0) throw InputError("track: video '" + path_ + "' has no frames");
        return false;
    }
    if (got != f.pixels.size())
        throw InputError("track: video '" + path_ + "' ends inside frame " + std::to_string(index_));
    ++index_;
    return true;
}

void FrameSource::rewind() {
    if (pipe_) {
        pipe_->close();  // stopped early: ffmpeg's SIGPIPE exit is expected
        pipe_.reset();
    }
    index_ = 0;
}

}  // namespace rasp
