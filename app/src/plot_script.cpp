// scripts/plots/*.py through Debian's python3 (it has python3-matplotlib and python3-h5py).
#include "rubble/app/plot_script.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace rubble::app {

namespace {
std::string fromEnvironment(const char* name, const char* fallback) {
    const char* value = std::getenv(name);
    return value && *value ? value : fallback;
}

/// RUBBLE_PLOTS_DIR if set; else <dir of the running executable>/../share/rubble/plots when it
/// exists (an installed `rubble`, `cmake --install`); else the source tree's scripts/plots (build tree).
std::string plotsDirectory() {
    if (const char* value = std::getenv("RUBBLE_PLOTS_DIR"); value && *value) return value;
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const std::filesystem::path installed = exe.parent_path().parent_path() / "share" / "rubble" / "plots";
        if (std::filesystem::is_directory(installed, ec)) return installed.string();
    }
    return RUBBLE_PLOTS_DIR;
}
}  // namespace

void runPlotScript(const std::string& script, const std::vector<std::string>& args) {
    const std::string python = fromEnvironment("RUBBLE_PLOT_PYTHON", RUBBLE_DEFAULT_PLOT_PYTHON);
    const std::string path = plotsDirectory() + "/" + script;
    std::vector<std::string> words{python, path};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot start " + path);
    if (pid == 0) {
        execv(python.c_str(), argv.data());
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error("plot script " + path + " failed (exit " +
                                 std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
}

}  // namespace rubble::app
