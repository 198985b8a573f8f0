#!/usr/bin/env bash
# The doc-test: runs every command line of README.md and docs/*.md against a build, so that the
# documentation cannot drift from the programs.
#
#   tools/doc-test.sh BUILD_DIR [PAGE.md ...]      (default: README.md and docs/*.md)
#
# The convention (also in docs/README.md):
#
# - A fenced code block with no info string (```) or with `sh` (```sh) is shell: every line in
#   it is typed as a user types it at the repository root (`./build/bin/hycar run config/...`).
#   The block runs as one bash script under `set -euo pipefail`, so a command may go on over
#   lines ending in a backslash, or hold a here-document.
# - A block with any other info string (```text, ```ini, ```json, ```c, ```console) is not run.
#   Usage synopses and printed output go in ```text blocks.
# - An HTML comment on the line just before the opening fence changes that, and is not shown
#   when the page is rendered:
#     <!-- doc-test: skip REASON -->   the block is not run; the test prints the reason.
#     <!-- doc-test: needs PATH -->    the block runs only when PATH exists (a package's data);
#                                      otherwise it is skipped, naming PATH.
#     <!-- doc-test: reduce SED -->    the block runs after the sed expression SED, e.g.
#                                      s/--runs 100/--runs 2/ (a long batch run shorter).
#     <!-- doc-test: exit N -->        the block must exit with status N (a command shown
#                                      failing on bad input): it stops at its first failure.
#     <!-- doc-test: file NAME -->     the block (any info string) is written to NAME in the
#                                      page's scratch directory for later blocks; not run.
#
# Each page gets a scratch directory holding copies of config/, maps/, tools/, docs/,
# tests/data/ and simulator/ (sources and headers), and `build`, a symbolic link to BUILD_DIR.
# The page's blocks run there in order, so a later block may read what an earlier one wrote
# (results/...); nothing is written into the source tree or the build tree. The scratch
# directory is removed at the end unless DOC_TEST_KEEP=1.
#
# Also checked: README.md holds at most 250 lines, and every relative link of the pages names a
# file that exists and, with a #fragment into a Markdown page, one of its headings (GitHub's
# anchors).
#
# Exit status: 0 when every block that ran exited 0; 1 when one failed (its page, its line and
# its command are printed); 2 for bad usage or a malformed marker.
set -uo pipefail

usage() {
  echo "usage: $0 BUILD_DIR [PAGE.md ...]" >&2
  exit 2
}
[[ $# -ge 1 ]] || usage
[[ $1 == -h || $1 == --help ]] && usage
build=$(cd "$1" 2>/dev/null && pwd) || {
  echo "doc-test: no build directory $1" >&2
  exit 2
}
shift
[[ -x $build/bin/hycar ]] || {
  echo "doc-test: $build/bin/hycar does not exist: build the tree first" >&2
  exit 2
}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root" || exit 2

if [[ $# -gt 0 ]]; then
  pages=("$@")
else
  pages=(README.md docs/*.md)
fi

scratch_root=$(mktemp -d "${TMPDIR:-/tmp}/hycar-doc-test.XXXXXX")
if [[ ${DOC_TEST_KEEP:-0} != 1 ]]; then
  trap 'rm -rf "$scratch_root"' EXIT
else
  echo "doc-test: scratch directories kept in $scratch_root"
fi

failures=0
blocks_run=0
commands_run=0
skipped=0
start=$SECONDS

fail() {
  echo "FAIL $*"
  failures=$((failures + 1))
}

# README.md: at most 250 lines.
readme_lines=$(wc -l <README.md)
if ((readme_lines > 250)); then
  fail "README.md: $readme_lines lines, more than 250"
else
  echo "ok   README.md: $readme_lines lines (at most 250)"
fi

# Relative links: the file exists; a #fragment into a page is one of its headings' anchors.
link_problems=$(python3 - "${pages[@]}" <<'PY'
import os, re, sys

def anchors(path):
    out, fenced = set(), False
    for line in open(path, encoding="utf-8"):
        if line.startswith("```"):
            fenced = not fenced
        m = None if fenced else re.match(r"#+ (.*)", line)
        if m:
            text = re.sub(r"[^\w\- ]", "", m.group(1).strip().lower())
            out.add(text.replace(" ", "-"))
    return out

for page in sys.argv[1:]:
    fenced = False
    for n, line in enumerate(open(page, encoding="utf-8"), 1):
        if line.startswith("```"):
            fenced = not fenced
        if fenced:
            continue
        for target in re.findall(r"\]\(([^)\s]+)\)", line):
            if re.match(r"[a-z]+:", target):
                continue
            path, _, frag = target.partition("#")
            full = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
            if not os.path.exists(full):
                print(f"{page}:{n}: link to {target}: no such file")
            elif frag and full.endswith(".md") and frag not in anchors(full):
                print(f"{page}:{n}: link to {target}: no heading with that anchor")
PY
)
if [[ -n $link_problems ]]; then
  while IFS= read -r problem; do fail "$problem"; done <<<"$link_problems"
else
  echo "ok   links of ${#pages[@]} pages"
fi

# A fresh scratch directory for one page.
make_scratch() {
  local dir=$1
  mkdir -p "$dir/tests" "$dir/simulator" || return 1
  cp -r config maps tools docs "$dir/" || return 1
  cp -r tests/data "$dir/tests/" || return 1
  cp -r simulator/include simulator/controllers "$dir/simulator/" || return 1
  ln -s "$build" "$dir/build"
}

heredoc_re="<<-?['\"]?([A-Za-z_]+)"
marker_re='^<!-- doc-test: ([a-z]+) ?(.*) -->$'

# Command lines in a block: lines that are not blank, not comments, not the continuation of a
# line ending in a backslash, and not inside a here-document.
count_commands() {
  local n=0 continued=0 heredoc="" line
  while IFS= read -r line; do
    if [[ -n $heredoc ]]; then
      [[ $line == "$heredoc" ]] && heredoc=""
      continue
    fi
    if ((continued == 0)) && [[ -n ${line//[[:space:]]/} && ! $line =~ ^[[:space:]]*# ]]; then
      n=$((n + 1))
    fi
    [[ $line =~ \\$ ]] && continued=1 || continued=0
    if [[ $line =~ $heredoc_re ]]; then
      heredoc=${BASH_REMATCH[1]}
    fi
  done <"$1"
  echo "$n"
}

# Runs one block: $1 page, $2 line of its first command, $3 file holding it, $4 scratch dir,
# $5 the exit status it must end with (0 but for an `exit N` marker).
run_block() {
  local page=$1 first=$2 body=$3 dir=$4 want=${5:-0}
  local script=$dir/.doc-test-block.sh where=$dir/.doc-test-where log=$dir/.doc-test-log
  local n t0 rc
  n=$(count_commands "$body")
  {
    echo 'set -eEuo pipefail'
    echo "trap 'rc=\$?; [[ -e $where ]] || echo \"\$LINENO \$rc\" > $where' ERR"
    cat "$body"
  } >"$script"
  rm -f "$where"
  t0=$(date +%s.%N)
  (cd "$dir" && bash "$script") </dev/null >"$log" 2>&1
  rc=$?
  local secs
  secs=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  blocks_run=$((blocks_run + 1))
  commands_run=$((commands_run + n))
  local head
  head=$(grep -v '^[[:space:]]*\(#.*\)\?$' "$body" | head -1)
  if ((rc == want)); then
    if ((want == 0)); then
      echo "ok   $page:$first: $n command(s), ${secs} s: $head"
    else
      echo "ok   $page:$first: $n command(s), ${secs} s, exit $rc as shown: $head"
    fi
    return
  fi
  if ((want != 0)); then
    fail "$page:$first: exit $rc, the page says $want: $head"
    echo "---- output (last 30 lines)"
    tail -n 30 "$log"
    echo "----"
    return
  fi
  local line=$first cmd=$head
  if [[ -e $where ]]; then
    local script_line code
    read -r script_line code <"$where"
    line=$((first + script_line - 3))
    cmd=$(sed -n "${line}p" "$page")
  fi
  fail "$page:$line: exit $rc: $cmd"
  echo "---- output (last 30 lines)"
  tail -n 30 "$log"
  echo "----"
}

for page in "${pages[@]}"; do
  [[ -f $page ]] || {
    fail "$page: no such page"
    continue
  }
  dir=$scratch_root/$(echo "$page" | tr '/' '_')
  make_scratch "$dir" || {
    fail "$page: cannot make the scratch directory $dir"
    continue
  }
  lineno=0
  in_block=0
  marker=""
  marker_arg=""
  prev=""
  body=""
  while IFS= read -r text || [[ -n $text ]]; do
    lineno=$((lineno + 1))
    if ((in_block == 0)); then
      if [[ $text =~ ^[[:space:]]+\`\`\` ]]; then
        fail "$page:$lineno: an indented code fence: the doc-test reads fences at the start of a line only"
      fi
      if [[ $text =~ ^\`\`\`(.*)$ ]]; then
        info=${BASH_REMATCH[1]}
        info=${info//[[:space:]]/}
        in_block=1
        block_first=$((lineno + 1))
        body=$dir/.doc-test-body
        : >"$body"
        marker=""
        marker_arg=""
        if [[ $prev =~ $marker_re ]]; then
          marker=${BASH_REMATCH[1]}
          marker_arg=${BASH_REMATCH[2]}
        elif [[ $prev == *doc-test:* ]]; then
          echo "doc-test: $page:$((lineno - 1)): malformed marker: $prev" >&2
          exit 2
        fi
        block_info=$info
      fi
      prev=$text
      continue
    fi
    if [[ $text != '```' ]]; then
      printf '%s\n' "$text" >>"$body"
      continue
    fi
    # The block ends here.
    in_block=0
    prev=$text
    shell=0
    [[ -z $block_info || $block_info == sh ]] && shell=1
    case $marker in
      file)
        [[ -n $marker_arg && $marker_arg != */* && $marker_arg != .* ]] || {
          echo "doc-test: $page:$((block_first - 2)): file needs a plain file name" >&2
          exit 2
        }
        cp "$body" "$dir/$marker_arg"
        echo "file $page:$block_first: $marker_arg written"
        continue
        ;;
      skip)
        if ((shell)); then
          skipped=$((skipped + 1))
          echo "skip $page:$block_first: $marker_arg"
        fi
        continue
        ;;
      needs)
        if ((shell)) && [[ ! -e $marker_arg ]]; then
          skipped=$((skipped + 1))
          echo "skip $page:$block_first: needs $marker_arg, which is not here"
          continue
        fi
        ;;
      reduce)
        if ((shell)); then
          sed -i -e "$marker_arg" "$body" || {
            echo "doc-test: $page:$((block_first - 2)): bad sed expression $marker_arg" >&2
            exit 2
          }
          echo "     $page:$block_first: reduced by $marker_arg"
        fi
        ;;
      exit)
        [[ $marker_arg =~ ^[0-9]+$ ]] || {
          echo "doc-test: $page:$((block_first - 2)): exit needs a status, got '$marker_arg'" >&2
          exit 2
        }
        ;;
      "") ;;
      *)
        echo "doc-test: $page:$((block_first - 2)): unknown marker '$marker'" >&2
        exit 2
        ;;
    esac
    ((shell)) || continue
    if [[ $marker == exit ]]; then
      run_block "$page" "$block_first" "$body" "$dir" "$marker_arg"
    else
      run_block "$page" "$block_first" "$body" "$dir"
    fi
  done <"$page"
  if ((in_block)); then
    fail "$page: a code block opened at line $((block_first - 1)) is never closed"
  fi
done

elapsed=$((SECONDS - start))
echo "doc-test: $blocks_run blocks run ($commands_run command lines), $skipped skipped," \
  "$failures failed, ${elapsed} s"
((failures == 0))
