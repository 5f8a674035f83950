# Sourced by run.sh and ik.sh: Pinocchio from PyPI (`pin`, which ships its headers) in a
# virtual environment under target/peers, Debian's Eigen 3.4, and `build_pinocchio SOURCE
# PROGRAM`, which compiles one of the C++ sides against them (-O3 -march=native) when the
# source is newer than the program.
work="$PWD/target/peers"
mkdir -p "$work"
if [ ! -x "$work/venv/bin/python" ]; then
    python3 -m venv "$work/venv"
    "$work/venv/bin/pip" install --quiet "pin==4.1.0"
fi
prefix="$("$work/venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"
if [ ! -d /usr/include/eigen3 ]; then
    (apt-get install -y libeigen3-dev || (apt-get update && apt-get install -y libeigen3-dev)) > "$work/apt.log"
fi

build_pinocchio() {
    local source="$1" program="$2"
    if [ ! -x "$program" ] || [ "$source" -nt "$program" ]; then
        echo "building $source against Pinocchio (about 2 minutes)" >&2
        # The definitions are those of Pinocchio's CMake config (boost::variant of 25 joint
        # types); no PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION, so the algorithms are compiled
        # here with these flags rather than taken from the wheel's library.
        g++ -std=c++17 -O3 -march=native -DNDEBUG \
            -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
            -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
            -I"$prefix/include" -I/usr/include/eigen3 \
            "$source" -o "$program"
    fi
}
