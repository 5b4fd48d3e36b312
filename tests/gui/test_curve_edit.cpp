#include "core/presets.h"
#include "tests/catch.h"
#include "ui/curve_edit.h"
#include "ui/point_style.h"
#include "ui/subclass_sizes.h"
#include "ui/view_mapping.h"

using namespace fsot;
using namespace fsot::ui;

TEST_CASE("dragging a control point stays between its neighbours and inside [0,1]") {
    ClassFunction f = ClassFunction::linear({{0.1, 0.2}, {0.5, 1.0}, {0.9, 0.3}});
    move_handle(f, 1, 0.95, 1.7);
    CHECK(f.points[1].c == Approx(0.9 - kMinControlGap));
    CHECK(f.points[1].w == 1.0);
    move_handle(f, 0, -3, -1);
    CHECK(f.points[0].c == 0.0);
    CHECK(f.points[0].w == 0.0);
    ClassFunction box = ClassFunction::box(0.2, 0.6);
    move_handle(box, 1, 0.1, 0.0);
    CHECK(box.hi == Approx(0.2 + kMinControlGap));
    CHECK_NOTHROW(box.validate("box"));
}

TEST_CASE("adding and removing control points keeps the curve valid") {
    ClassFunction f = ClassFunction::staircase({{0, 1}, {0.5, 0.5}});
    CHECK(insert_control_point(f, 0.25, 0.75) == 1);
    CHECK(f.points.size() == 3);
    CHECK(insert_control_point(f, 0.25 + kMinControlGap / 2, 0.1) == -1);
    CHECK_NOTHROW(f.validate("f"));
    CHECK(remove_control_point(f, 0));
    CHECK(remove_control_point(f, 0));
    CHECK_FALSE(remove_control_point(f, 0));  // the last one stays
    CHECK(f.points.size() == 1);
}

TEST_CASE("switching function types keeps the shape where it can") {
    ClassFunction f = ClassFunction::box(0.25, 0.75);
    convert_function(f, ClassFunctionKind::Staircase);
    CHECK_NOTHROW(f.validate("f"));
    for (double c : {0.1, 0.3, 0.6, 0.8}) CHECK(f(c) == ClassFunction::box(0.25, 0.75)(c));
    convert_function(f, ClassFunctionKind::Box);
    CHECK(f.lo == 0.25);
    CHECK(f.hi == 0.75);
}

TEST_CASE("curve presets are valid and give the subclasses they promise") {
    for (CurvePreset p : {CurvePreset::Constant, CurvePreset::RampUp, CurvePreset::RampDown,
                          CurvePreset::StaircaseEqual, CurvePreset::StaircasePowerOf2})
        CHECK_NOTHROW(make_curve_preset(p, 4).validate(to_string(p)));
    Scene scene = make_preset("blue-noise");
    scene.points.count = 1024;
    auto sizes = subclass_sizes(scene, make_curve_preset(CurvePreset::StaircasePowerOf2, 4));
    REQUIRE(sizes.size() == 4);
    CHECK(sizes[0].size == 1024);
    CHECK(sizes[1].size == 512);
    CHECK(sizes[2].size == 256);
    CHECK(sizes[3].size == 128);
    auto equal = subclass_sizes(scene, make_curve_preset(CurvePreset::StaircaseEqual, 4));
    REQUIRE(equal.size() == 4);
    CHECK(equal[3].size == 256);
}

TEST_CASE("normalising scales the maximum to exactly 1") {
    ClassFunction f = ClassFunction::linear({{0, 0.2}, {1, 0.6}});
    normalise_function(f);
    CHECK(f.points[1].w == 1.0);
    CHECK(f.points[0].w == Approx(1.0 / 3));
    CHECK_NOTHROW(f.validate("f"));
}

TEST_CASE("two-class subclasses and point colours follow the class functions") {
    Scene scene = make_preset("two-class");
    auto sizes = subclass_sizes(scene, scene.classes[0].function);
    REQUIRE(sizes.size() == 2);
    CHECK(sizes[0].size == 1024);
    CHECK(sizes[1].size == 512);
    std::vector<int> strongest = strongest_classes(scene);
    CHECK(strongest[0] == 0);
    CHECK(strongest[1023] == 1);
    PointFilter filter;
    filter.class_visible = {true, false};
    auto colors = point_colors(scene, strongest, filter);
    CHECK((colors[0] >> 24) == 255);
    CHECK((colors[1023] >> 24) == 0);
    filter = PointFilter{};
    filter.only_subclass = true;
    filter.subclass_class = 1;
    filter.subclass_threshold = 0.5;
    colors = point_colors(scene, strongest, filter);
    CHECK((colors[0] >> 24) == 0);
    CHECK((colors[1023] >> 24) == 255);
}

TEST_CASE("zooming keeps the point under the cursor in place") {
    PointViewCamera camera;
    const double w = 800, h = 600;
    ViewMapping m = map_view(camera, w, h, false);
    CHECK(m.to_domain_x(m.to_pixel_x(0.3)) == Approx(0.3));
    CHECK(m.to_pixel_y(1.0) < m.to_pixel_y(0.0));  // y upwards
    const double px = 500, py = 200, x = m.to_domain_x(px), y = m.to_domain_y(py);
    zoom_about(camera, px, py, 2.5, w, h, false);
    ViewMapping z = map_view(camera, w, h, false);
    CHECK(z.to_pixel_x(x) == Approx(px));
    CHECK(z.to_pixel_y(y) == Approx(py));
    pan_by(camera, 10, -5, w, h, false);
    ViewMapping p = map_view(camera, w, h, false);
    CHECK(p.to_pixel_x(x) == Approx(px + 10));
    CHECK(p.to_pixel_y(y) == Approx(py - 5));
}
