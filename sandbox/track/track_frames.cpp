#include "sandbox/track/track_frames.h"

#include <sys/wait.h>

#include <algorithm>
#include <filesystem>

#include "sandbox/core/errors.h"

namespace rasp {

namespace fs = std::filesystem;

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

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
    const std::string cmd = "ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 " +
                            shellQuote(path) + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) throw InputError("track: cannot run ffprobe for '" + path + "'");
    char buf[512] = {0};
    const size_t got = fread(buf, 1, sizeof buf - 1, p);
    buf[got] = 0;
    const int status = pclose(p);
    if (status != 0 || std::sscanf(buf, "%d,%d", &width_, &height_) != 2 || width_ < 1 || height_ < 1)
        throw InputError("track: ffprobe cannot read the size of video '" + path + "' (expected a video file): " +
                         std::string(buf));
}

FrameSource::~FrameSource() {
    if (pipe_) pclose(pipe_);
}

void FrameSource::closePipe() {
    if (!pipe_) return;
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    if (status != 0)
        throw InputError("track: ffmpeg failed decoding '" + path_ + "' (exit status " +
                         std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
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
        const std::string cmd = "ffmpeg -v error -nostdin -i " + shellQuote(path_) + " -f rawvideo -pix_fmt gray -";
        pipe_ = popen(cmd.c_str(), "r");
        if (!pipe_) throw InputError("track: cannot run ffmpeg for '" + path_ + "'");
    }
    f.width = width_;
    f.height = height_;
    f.pixels.resize(size_t(width_) * height_);
    const size_t got = fread(f.pixels.data(), 1, f.pixels.size(), pipe_);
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
        pclose(pipe_);  // stopped early: ffmpeg's SIGPIPE exit is expected
        pipe_ = nullptr;
    }
    index_ = 0;
}

}  // namespace rasp
