#include "volume/point_file.h"

#include "core/error.h"
#include "io/io.h"
#include "io/text.h"

#include <cmath>
#include <vector>

namespace smap::volume {

PointMatrix parse_xyz(const std::string& text) {
    std::vector<Vec3> points;
    io::text::TokenReader reader(text.data(), text.data() + text.size());
    while (reader.next()) {
        const int line = reader.line();
        Vec3 p;
        for (int c = 0; c < 3; ++c) {
            if (c > 0 && !reader.next_on_line())
                fail(SMAP_ERROR_PARSE, "xyz line " + std::to_string(line) + ": expected 3 numbers, found " +
                                           std::to_string(c));
            if (!reader.read_double(p[c]))
                fail(SMAP_ERROR_PARSE, "xyz line " + std::to_string(line) + ": '" + reader.token() + "' is not a number");
            if (!std::isfinite(p[c]))
                fail(SMAP_ERROR_NON_FINITE_COORDINATE, "xyz line " + std::to_string(line) + ": coordinate is not finite");
        }
        if (reader.next_on_line())
            fail(SMAP_ERROR_PARSE, "xyz line " + std::to_string(line) + ": more than 3 numbers ('" + reader.token() + "')");
        points.push_back(p);
    }
    PointMatrix out(Eigen::Index(points.size()), 3);
    for (size_t i = 0; i < points.size(); ++i) out.row(Eigen::Index(i)) = points[i].transpose();
    return out;
}

PointMatrix read_xyz(const std::string& path) {
    const std::vector<uint8_t> bytes = io::read_file(path);
    return parse_xyz(std::string(bytes.begin(), bytes.end()));
}

std::string format_xyz(const Eigen::MatrixXd& values, const FieldEvaluation* jacobians) {
    const bool with_jacobians = jacobians && jacobians->gradient[0].rows() == values.rows() && values.cols() >= 3;
    std::string out;
    out.reserve(size_t(values.rows()) * (with_jacobians ? 240 : 64));
    for (Eigen::Index i = 0; i < values.rows(); ++i) {
        for (Eigen::Index c = 0; c < values.cols(); ++c) {
            if (c > 0) out += ' ';
            io::text::append_double(out, values(i, c));
        }
        if (with_jacobians) {
            const Eigen::Matrix3d j = jacobians->jacobian(i);
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) {
                    out += ' ';
                    io::text::append_double(out, j(r, c));
                }
        }
        out += '\n';
    }
    return out;
}

void write_xyz(const std::string& path, const Eigen::MatrixXd& values, const FieldEvaluation* jacobians) {
    const std::string text = format_xyz(values, jacobians);
    io::write_file(path, reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

}  // namespace smap::volume
