// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The scene JSON with materials, emitters and lights (docs/simulate.md), with the same FILE:LINE errors as
// every other reader.
#ifndef STAIRCAST_IO_OPTICAL_SCENE_IO_H
#define STAIRCAST_IO_OPTICAL_SCENE_IO_H

#include <staircast/io/scene_io.h>
#include <staircast/simulate/Optical_scene_2.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace staircast {

namespace internal {

inline void check_keys(const std::string& path, const Json_value& object, std::initializer_list<const char*> allowed, const std::string& what)
{
  for (const auto& m : object.members) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || m.first == a;
    if (!ok) throw Input_error(path, m.second.line, what + ": unknown key " + excerpt(m.first));
  }
}

inline const Json_value& required(const std::string& path, const Json_value& object, const char* key, const std::string& what)
{
  const Json_value* v = object.find(key);
  if (!v) throw Input_error(path, object.line, what + ": missing key '" + key + "'");
  return *v;
}

// An integer in [lo, hi]; `bounds` names them for the message ("between 1 and 10^7").
inline long long json_integer(const std::string& path, const Json_value& v, const std::string& what, long long lo, long long hi,
                              const char* bounds)
{
  double d = 0;
  const bool integer = v.type == Json_value::Type::number && !parse_double(v.text, d) && std::isfinite(d) && d == std::floor(d);
  if (!integer || d < static_cast<double>(lo) || d > static_cast<double>(hi))
    throw Input_error(path, v.line, what + " must be an integer " + bounds);
  return static_cast<long long>(d);
}

// Calls f(item, what) for every element of root's array `key`, when root has one; every element must be an
// object; `what` names it ("emitter 3") for messages.
template <class F>
void for_each_object(const std::string& path, const Json_value& root, const char* key, const char* noun, F f)
{
  const Json_value* array = root.find(key);
  if (!array) return;
  if (array->type != Json_value::Type::array) throw Input_error(path, array->line, std::string("'") + key + "' must be an array");
  for (std::size_t i = 0; i < array->items.size(); ++i) {
    const Json_value& item = array->items[i];
    const std::string what = std::string(noun) + " " + std::to_string(i);
    if (item.type != Json_value::Type::object) throw Input_error(path, item.line, what + " must be an object");
    f(item, what);
  }
}

}  // namespace internal

// A scene JSON with materials held in memory, `path` standing for the file in messages.
template <class FT>
Optical_scene_2<FT> read_optical_scene_json_text(const std::string& path, std::string_view text,
                                                 Number_reading reading = Number_reading::nearest_double)
{
  using internal::Json_value;
  using T = Json_value::Type;
  Optical_scene_2<FT> s;
  internal::Scene_document<FT> doc = internal::parse_scene_json<FT>(path, text, reading);
  const std::vector<std::pair<std::size_t, Json_value>> objects = std::move(doc.rectangle_objects);
  const std::size_t count = doc.rectangles.size();
  s.geometry = internal::scene_of_document(path, doc, reading, nullptr);  // rectangles and box, with their own checks
  const Json_value& root = doc.top;
  s.materials = {{"absorber", Material_type::absorber, FT(1)}, {"mirror", Material_type::mirror, FT(1)},
                 {"glass", Material_type::glass, FT(3) / FT(2)}};
  std::map<std::string, std::size_t> by_name = {{"absorber", 0}, {"mirror", 1}, {"glass", 2}};
  if (const Json_value* mats = root.find("materials")) {
    if (mats->type != T::object) throw Input_error(path, mats->line, "'materials' must be an object of named materials");
    for (const auto& [name, m] : mats->members) {
      const std::string what = "material " + excerpt(name);
      if (by_name.count(name)) throw Input_error(path, m.line, what + " is defined twice or redefines a built-in one");
      if (m.type != T::object) throw Input_error(path, m.line, what + " must be an object");
      internal::check_keys(path, m, {"type", "ior"}, what);
      const Json_value& type = internal::required(path, m, "type", what);
      Material_2<FT> mat{name, Material_type::absorber, FT(1)};
      if (type.type != T::string) throw Input_error(path, type.line, what + ": 'type' must be a string");
      if (type.text == "absorber") mat.type = Material_type::absorber;
      else if (type.text == "mirror") mat.type = Material_type::mirror;
      else if (type.text == "glass") mat.type = Material_type::glass;
      else throw Input_error(path, type.line, what + ": unknown type " + excerpt(type.text) + " (absorber, mirror or glass)");
      const Json_value* ior = m.find("ior");
      if (mat.type == Material_type::glass) {
        if (!ior) throw Input_error(path, m.line, what + ": glass needs 'ior'");
        double d = 0;
        if (ior->type != T::number || parse_double(ior->text, d) || !std::isfinite(d) || !(d > 0))
          throw Input_error(path, ior->line, what + ": 'ior' must be a finite number > 0");
        if (auto err = internal::parse_number(ior->text, reading, mat.ior)) throw Input_error(path, ior->line, what + ": " + *err);
      } else if (ior) {
        throw Input_error(path, ior->line, what + ": 'ior' is for glass only");
      }
      by_name[name] = s.materials.size();
      s.materials.push_back(mat);
    }
  }
  s.material_of.assign(count, 0);
  for (const auto& [i, item] : objects) {  // the rectangles given as objects: their other members
    const std::string what = "rectangle " + std::to_string(i);
    internal::check_keys(path, item, {"material"}, what);
    if (const Json_value* mat = item.find("material")) {
      if (mat->type != T::string) throw Input_error(path, mat->line, what + ": 'material' must be a string");
      const auto it = by_name.find(mat->text);
      if (it == by_name.end()) throw Input_error(path, mat->line, what + ": unknown material " + excerpt(mat->text));
      s.material_of[i] = it->second;
    }
  }
  internal::for_each_object(path, root, "emitters", "emitter", [&](const Json_value& e, const std::string& what) {
    const Json_value& type = internal::required(path, e, "type", what);
    if (type.type != T::string || (type.text != "ray" && type.text != "fan"))
      throw Input_error(path, type.line, what + ": 'type' must be \"ray\" or \"fan\"");
    Emitter_2<FT> em;
    const auto origin = internal::json_numbers<FT>(path, internal::required(path, e, "origin", what), 2, reading, what + " origin");
    if (type.text == "ray") {
      internal::check_keys(path, e, {"type", "origin", "direction"}, what);
      const Json_value& dv = internal::required(path, e, "direction", what);
      const auto d = internal::json_numbers<FT>(path, dv, 2, reading, what + " direction");
      em.ray = Query_ray_2<FT>(origin[0], origin[1], d[0], d[1]);
      if (em.ray.has_zero_direction()) throw Input_error(path, dv.line, what + ": zero direction");
    } else {
      internal::check_keys(path, e, {"type", "origin", "count"}, what);
      const Json_value& cv = internal::required(path, e, "count", what);
      const long long c = internal::json_integer(path, cv, what + ": count", 1, 10000000, "between 1 and 10^7");
      em.ray = Query_ray_2<FT>(origin[0], origin[1], FT(1), FT(0));
      em.fan_count = static_cast<std::size_t>(c);
    }
    s.emitters.push_back(em);
  });
  internal::for_each_object(path, root, "lights", "light", [&](const Json_value& l, const std::string& what) {
    internal::check_keys(path, l, {"position"}, what);
    const auto p = internal::json_numbers<FT>(path, internal::required(path, l, "position", what), 2, reading, what + " position");
    s.lights.push_back({p[0], p[1]});
  });
  if (const Json_value* md = root.find("max_depth")) {
    const long long d = internal::json_integer(path, *md, "'max_depth'", 0, 100000000, "between 0 and 10^8");
    s.max_depth = static_cast<int>(d);
  }
  return s;
}

// A scene with materials: a scene JSON, or a rectangles CSV (every rectangle an absorber).
template <class FT>
Optical_scene_2<FT> read_optical_scene(const std::string& path, Number_reading reading = Number_reading::nearest_double)
{
  if (internal::ends_with(path, ".json")) {
    const internal::File_bytes file(path);
    return read_optical_scene_json_text<FT>(path, file.text(), reading);
  }
  Optical_scene_2<FT> s;
  s.geometry = read_scene<FT>(path, reading);
  s.materials = {{"absorber", Material_type::absorber, FT(1)}};
  s.material_of.assign(s.geometry.size(), 0);
  return s;
}

}  // namespace staircast

#endif
