// Where the project's data folder is (AISKETCH_DATA; else <prefix>/share/aisketch/data beside an
// installed <prefix>/bin/aisketch; else the source tree's data/), and how a robot name like
// "uarm_swift_pro_v4" resolves to its profile file.
#pragma once

#include <string>

namespace aisketch {

// The robot every command plans for unless told otherwise: data/robots/uarm_swift_pro_v4.json.
inline constexpr const char* kDefaultRobot = "uarm_swift_pro_v4";

std::string data_dir();
std::string web_dir();
// The station's job database by default (DATA/station/jobs.db), and the terminal token file `serve`
// keeps beside a database (DB.terminal-token).
std::string default_station_db();
std::string terminal_token_file_for(
    const std::string&
        db);  // the station's page: AISKETCH_WEB, else the installed share/aisketch/web, else the source tree's web/
// The read-only corpora and pretrained weights: AISKETCH_SHARED, else the shared/ folder beside the checkout.
std::string shared_dir();
// Per-user cache of derived files (the fast-loading face models): AISKETCH_CACHE, else
// $XDG_CACHE_HOME/aisketch, else ~/.cache/aisketch; empty when AISKETCH_CACHE is "off" or no home is known.
std::string cache_dir();
std::string resolve_robot_profile(const std::string& name_or_path);

}  // namespace aisketch
