// SPDX-License-Identifier: Apache-2.0
// src/cli/statistics.cpp — statistics as JSON (JsonCpp) and as text.
#include "src/cli/statistics.hpp"

#include "src/version.hpp"

#include <json/json.h>

#include <cstdio>
#include <sstream>

namespace lanecast {

namespace {
constexpr const char* kVersion = kVersionString;

Json::Value u64(std::uint64_t v) { return Json::Value(static_cast<Json::UInt64>(v)); }
}  // namespace

std::string stats_to_json(const RunStats& s) {
    Json::Value root(Json::objectValue);
    root["version"] = kVersion;
    root["mode"] = s.mode;
    root["scene"] = s.scene;
    root["backend"] = s.backend;
    root["isa"] = s.isa;
    root["accuracy"] = s.accuracy;
    root["threads"] = s.threads;
    root["width"] = s.width;
    root["height"] = s.height;
    root["samples_per_pixel"] = s.samples_per_pixel;
    Json::Value effects(Json::arrayValue);
    for (const auto& e : s.effects) effects.append(e);
    root["effects"] = effects;
    Json::Value rays(Json::objectValue);
    rays["primary"] = u64(s.rays.primary);
    rays["shadow"] = u64(s.rays.shadow);
    rays["area_shadow"] = u64(s.rays.area_shadow);
    rays["reflection"] = u64(s.rays.reflection);
    rays["refraction"] = u64(s.rays.refraction);
    rays["transmitted_shadow"] = u64(s.rays.transmitted_shadow);
    rays["interface_probe"] = u64(s.rays.interface_probe);
    rays["pruned"] = u64(s.rays.pruned);
    rays["total"] = u64(s.rays.total());
    root["rays"] = rays;
    Json::Value checksum(Json::objectValue);
    checksum["hits"] = u64(s.primary_hits);
    checksum["sum_t"] = s.primary_sum_t;
    if (s.mode == "trace") checksum["sum_prim"] = u64(s.sum_prim);
    root["primary_checksum"] = checksum;
    if (s.mode == "trace") {
        Json::Value trace(Json::objectValue);
        trace["rays"] = s.ray_kind;
        trace["repeat"] = s.repeat;
        trace["occluded"] = u64(s.occluded);
        Json::Value reps(Json::arrayValue);
        for (double r : s.repeat_seconds) reps.append(r);
        trace["repeat_seconds"] = reps;
        root["trace"] = trace;
    }
    Json::Value secs(Json::objectValue);
    secs["load"] = s.seconds.load;
    secs["build"] = s.seconds.build;
    secs["render"] = s.seconds.render;
    secs["write"] = s.seconds.write;
    secs["total"] = s.seconds.total;
    root["seconds"] = secs;
    root["mrays_per_second"] = s.mrays_per_second;
    if (s.accel.present) {
        Json::Value bvh(Json::objectValue);
        bvh["build_seconds"] = s.accel.build_seconds;
        bvh["nodes"] = u64(s.accel.nodes);
        bvh["leaves"] = u64(s.accel.leaves);
        bvh["primitives"] = u64(s.accel.primitives);
        bvh["memory_bytes"] = u64(s.accel.memory_bytes);
        bvh["bytes_per_primitive"] =
            s.accel.primitives ? double(s.accel.memory_bytes) / double(s.accel.primitives) : 0.0;
        root["bvh"] = bvh;
        root["memory_bytes"] = u64(s.accel.memory_bytes);
    }
    if (!s.output.empty()) root["output"] = s.output;
    Json::StreamWriterBuilder builder;
    builder["indentation"] = "  ";
    builder["precision"] = 17;
    return Json::writeString(builder, root) + "\n";
}

std::string stats_to_text(const RunStats& s) {
    std::ostringstream o;
    char line[256];
    o << "lanecast " << kVersion << "  " << s.mode << "  " << s.scene << "\n";
    std::snprintf(line, sizeof line, "  image      %d x %d, %d spp, backend %s (%s), %d thread%s\n", s.width, s.height,
                  s.samples_per_pixel, s.backend.c_str(), s.isa.c_str(), s.threads, s.threads == 1 ? "" : "s");
    o << line;
    o << "  accuracy   " << s.accuracy << "\n";
    o << "  effects   ";
    for (const auto& e : s.effects) o << " " << e;
    if (s.effects.empty()) o << " (none)";
    o << "\n";
    std::snprintf(line, sizeof line,
                  "  rays       primary %llu, shadow %llu, area shadow %llu, reflection %llu, refraction %llu, "
                  "through glass %llu, interface probes %llu (pruned %llu)\n",
                  static_cast<unsigned long long>(s.rays.primary), static_cast<unsigned long long>(s.rays.shadow),
                  static_cast<unsigned long long>(s.rays.area_shadow), static_cast<unsigned long long>(s.rays.reflection),
                  static_cast<unsigned long long>(s.rays.refraction),
                  static_cast<unsigned long long>(s.rays.transmitted_shadow),
                  static_cast<unsigned long long>(s.rays.interface_probe),
                  static_cast<unsigned long long>(s.rays.pruned));
    o << line;
    std::snprintf(line, sizeof line, "  checksum   hits %llu, sum t %.9f\n", static_cast<unsigned long long>(s.primary_hits),
                  s.primary_sum_t);
    o << line;
    if (s.mode == "trace") {
        std::snprintf(line, sizeof line, "  trace      %s rays x %d, sum prim %llu, occluded %llu\n", s.ray_kind.c_str(),
                      s.repeat, static_cast<unsigned long long>(s.sum_prim), static_cast<unsigned long long>(s.occluded));
        o << line;
    }
    if (s.accel.present) {
        std::snprintf(line, sizeof line, "  bvh        %llu nodes, %llu leaves, %.1f MiB (%.1f B/prim), built in %.3f s\n",
                      static_cast<unsigned long long>(s.accel.nodes), static_cast<unsigned long long>(s.accel.leaves),
                      double(s.accel.memory_bytes) / (1024.0 * 1024.0),
                      s.accel.primitives ? double(s.accel.memory_bytes) / double(s.accel.primitives) : 0.0,
                      s.accel.build_seconds);
        o << line;
    }
    std::snprintf(line, sizeof line, "  seconds    load %.3f, build %.3f, render %.3f, write %.3f, total %.3f\n",
                  s.seconds.load, s.seconds.build, s.seconds.render, s.seconds.write, s.seconds.total);
    o << line;
    std::snprintf(line, sizeof line, "  throughput %.2f Mrays/s\n", s.mrays_per_second);
    o << line;
    return o.str();
}

}  // namespace lanecast
