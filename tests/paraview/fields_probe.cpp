// rubble_fields_probe DIR: writes DIR/fields.h5 + DIR/fields.xdmf through FieldsWriter with values
// whose every component is distinct and known, for paraview_check.py to read back in ParaView. One
// snapshot at t = 0: three particles (velocity, angular velocity, force, torque), two contacts, two
// walls (a square of two triangles, one triangle) and three hexahedra, element 2 eroded (asked for).
#include "rubble/engine/io/fields_writer.hpp"

#include <array>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: rubble_fields_probe DIR\n";
        return 2;
    }
    try {
        const std::filesystem::path dir = argv[1];
        std::filesystem::create_directories(dir);
        using V = Eigen::Vector3d;
        // Particle p: velocity (10p+1, 10p+2, 10p+3), angular velocity +100, force +200, torque +300.
        std::vector<V> x, v, w, force, torque;
        for (int p = 0; p < 3; ++p) {
            const V base(10 * p + 1, 10 * p + 2, 10 * p + 3);
            x.emplace_back(p, 0, 0);
            v.push_back(base);
            w.push_back(base + V::Constant(100));
            force.push_back(base + V::Constant(200));
            torque.push_back(base + V::Constant(300));
        }
        const std::vector<double> radius{0.6, 0.6, 0.6};
        const std::vector<std::uint32_t> id{0, 1, 2};
        const std::vector<std::array<std::uint32_t, 2>> pairs{{0, 1}, {1, 2}};
        const std::vector<double> normal_force{7.5, 8.5};
        const std::vector<V> square{{0, 0, -1}, {1, 0, -1}, {1, 1, -1}, {0, 1, -1}}, roof{{0, 0, 3}, {1, 0, 3}, {0, 1, 3}};
        const std::vector<std::array<std::uint32_t, 3>> square_triangles{{0, 1, 2}, {0, 2, 3}}, roof_triangles{{0, 1, 2}};
        const std::vector<rubble::io::WallSurface> walls{{"floor", square, square_triangles}, {"roof", roof, roof_triangles}};

        // Three hexahedra in a row on 4 x 2 x 2 nodes, element 2 eroded; element e has the stress
        // xx yy zz xy yz zx = 10 e + (1 .. 6).
        std::vector<V> nodes, displacement, velocity;
        for (int n = 0; n < 16; ++n) {
            nodes.emplace_back(0.5 * (n % 4), 0.5 * (n / 4 % 2), 0.5 * (n / 8));
            displacement.emplace_back(0.01 * n, 0.02 * n, 0.03 * n);
            velocity.emplace_back(n + 0.1, n + 0.2, n + 0.3);
        }
        const auto node = [](std::uint32_t i, std::uint32_t j, std::uint32_t k) { return i + 4 * (j + 2 * k); };
        std::vector<std::array<std::uint32_t, 8>> hexahedra;
        std::vector<std::array<double, 6>> stress;
        for (std::uint32_t e = 0; e < 3; ++e) {
            hexahedra.push_back({node(e, 0, 0), node(e + 1, 0, 0), node(e + 1, 1, 0), node(e, 1, 0), node(e, 0, 1),
                                 node(e + 1, 0, 1), node(e + 1, 1, 1), node(e, 1, 1)});
            const double b = 10.0 * e;
            stress.push_back({b + 1, b + 2, b + 3, b + 4, b + 5, b + 6});
        }
        const std::vector<std::uint8_t> alive{1, 1, 0};
        const std::vector<double> plastic_strain{0.01, 0.02, 0.03}, damage{0.25, 0.5, 1.0};
        rubble::io::MeshFields mesh;
        mesh.position = nodes;
        mesh.displacement = displacement;
        mesh.velocity = velocity;
        mesh.hexahedra = hexahedra;
        mesh.alive = alive;
        mesh.stress = stress;
        mesh.plastic_strain = plastic_strain;
        mesh.damage = damage;
        mesh.eroded = true;

        rubble::io::FieldsWriter writer(dir / "fields.h5", dir / "fields.xdmf");
        writer.writeParticles(0.0, x, v, w, radius, id);
        writer.writeParticleForces(0.0, force, torque);
        writer.writeContacts(0.0, pairs, normal_force);
        writer.writeWalls(0.0, walls);
        writer.writeMesh(0.0, mesh);
        writer.close();
    } catch (const std::exception& e) {
        std::cerr << "rubble_fields_probe: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
