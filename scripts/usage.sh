# Sourced by the shell scripts in scripts/, not run: --help and bad arguments handled one way.
#   help_if_asked "$@"   prints the script's header comment and exits 0 when its first argument
#                        is -h or --help
#   usage_error MESSAGE  one line on stderr, "NAME: MESSAGE (NAME --help says more)", exit 2
#   no_arguments "$@"    usage_error unless there are none
#   at_most N "$@"       usage_error when there are more than N, or one of them is an option
#   bench_options_ok BIN OPTIONS...
#                        usage_error with the bench's own line when `BIN bench OPTIONS` has an
#                        unknown option (the bench stops at one before it reads the --help after it)
# The name in messages is $script_name when the script sets it (a Slurm task runs a copy of its
# script under another name), else the script's file name.
script_help() {  # the comment block under the #! line
  awk 'NR == 1 || /^#SBATCH/ { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"
}
help_if_asked() {
  case "${1:-}" in -h|--help) script_help; exit 0 ;; esac
}
usage_error() {
  local name=${script_name:-$(basename "$0")}
  echo "$name: $* ($name --help says more)" >&2
  exit 2
}
no_arguments() {
  [ $# -eq 0 ] || usage_error "takes no arguments, got '$*'"
}
at_most() {
  local n=$1; shift
  local a
  for a in "$@"; do [[ $a == -* ]] && usage_error "unknown option '$a'"; done
  [ $# -le "$n" ] || usage_error "takes at most $n argument(s), got $#: '$*'"
}
bench_options_ok() {
  local bin=$1 message; shift
  message=$("$bin" bench "$@" --help 2>&1 >/dev/null | head -n 1) || usage_error "${message:-bad bench options}"
}
