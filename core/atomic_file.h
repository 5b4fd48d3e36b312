#pragma once
#include <functional>
#include <ostream>
#include <string>

namespace fsot {

// The file that writing `path` must replace: `path` itself, or where its chain of symbolic links
// ends (so that `-o link` writes through the link instead of replacing it).
std::string resolve_output_path(const std::string& path);

// Checks, before any work, that `path` can be written: its folder exists and takes new files, and
// `path` is not a folder or a device. Throws an Error "OPTION PATH: why" with the system's reason
// (`option` names the flag or key for people, e.g. "-o").
void check_output_path(const std::string& path, const std::string& option);

// True when two output paths name the same file (through links, ".." or hard links).
bool same_output_file(const std::string& a, const std::string& b);

// A file written to a temporary name beside its target and renamed into place by commit(), so
// that a failure leaves no partial file behind: destroyed uncommitted, it removes its temporary
// file. Temporary files are removed too when the process is ended by SIGINT, SIGTERM or SIGHUP.
// Several staged files committed one after another make a run write all of its outputs or none
// (short of a failing rename).
class StagedFile {
  public:
    StagedFile(const std::string& path, const std::function<void(std::ostream&)>& write,
               bool binary = false);
    ~StagedFile();
    StagedFile(const StagedFile&) = delete;
    StagedFile& operator=(const StagedFile&) = delete;

    void commit();

  private:
    std::string path_, target_, temp_;
    int slot_ = -1;  // in the signal handler's list of temporary files
    bool committed_ = false;
};

// The same for writers that take a path (cairo, OpenImageIO, save_scene): they write temp(), a
// name beside the file that ends in the file's own extension (`photo.png`: `photo.tmpPID.N.png`,
// so that writers choosing the format by extension choose the same one); commit() renames it
// into place. Destroyed uncommitted, it removes temp() (also on SIGINT, SIGTERM, SIGHUP).
class StagedPath {
  public:
    explicit StagedPath(const std::string& path);
    ~StagedPath();
    StagedPath(const StagedPath&) = delete;
    StagedPath& operator=(const StagedPath&) = delete;

    const std::string& path() const { return path_; }
    const std::string& temp() const { return temp_; }
    // `message` with temp() named as path(): a writer's error names the file the user gave.
    std::string named(std::string message) const;
    void commit();

  private:
    std::string path_, target_, temp_;
    int slot_ = -1;
    bool committed_ = false;
};

// Stages and commits at once. Throws an Error naming the file, with the system's reason.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool binary = false);

}  // namespace fsot
