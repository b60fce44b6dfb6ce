// Uses the installed pendular: reads a case with io::CaseDictionary and derives the contact time
// with contact::ContactParameters (tests/install/installAndUse.sh checks what it prints).
#include <cstdio>
#include <exception>

#include "contact/ContactParameters.hpp"
#include "core/Version.hpp"
#include "io/CaseDictionary.hpp"
#include "io/InputError.hpp"

int main(int argc, char** argv) {
    using namespace pendular;
    if (argc != 2) {
        std::fprintf(stderr, "usage: downstream CASE_DIR\n");
        return 2;
    }
    try {
        const auto dict = io::CaseDictionary::read(argv[1]);
        const double e = dict.getReal("contact.restitution", 0.9, core::Range::leftOpen(0.0, 1.0));
        const double kn = dict.getReal("contact.stiffness", core::Range::positive());
        const double meff = dict.getReal("particles.effectiveMass", core::Range::positive());
        dict.checkAllUsed();
        const double etan = contact::ContactParameters::normalDamping(meff, kn, e);
        std::printf("pendular %s\n", pendular::version);
        std::printf("contactTime %.9g\n", contact::ContactParameters::contactTime(meff, kn, etan));
        std::printf("restitution %.9g\n", contact::ContactParameters::restitution(meff, kn, etan));
        // An InputError thrown inside libpendularIO is caught here by its type.
        io::CaseDictionary::fromOverrides({"contact.restitution=2"})
            .getReal("contact.restitution", core::Range::leftOpen(0.0, 1.0));
    } catch (const io::InputError& error) {
        std::printf("InputError: %s\n", error.what());
        return 0;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "downstream: %s\n", error.what());
        return 1;
    }
    std::fprintf(stderr, "downstream: no InputError for contact.restitution = 2\n");
    return 1;
}
