#!/usr/bin/env bash
# Every relative link in the given Markdown files must resolve: `](target)` and `src="target"`, relative to the
# file's own folder, to an existing file or folder; a `#anchor` must name a heading of the target Markdown file
# (GitHub's slugs: lower case, punctuation dropped, spaces to hyphens). Links with a scheme (https:, mailto:)
# and anything inside ``` code blocks are not checked.
# Usage: check_links.sh FILE.md|DIR...  (a DIR stands for its *.md files)   Prints FILE:LINE: broken link TARGET for each; exit 1 if any, or if no link.
set -u
slugs() {  # heading slugs of one Markdown file, one per line
  awk '/^```/ {code = !code; next} !code && /^#+ / {sub(/^#+ +/, ""); print}' "$1" |
    tr '[:upper:]' '[:lower:]' | sed -e 's/[^a-z0-9 _-]//g' -e 's/ /-/g'
}
files=()
for a in "$@"; do
  if [ -d "$a" ]; then files+=("$a"/*.md); else files+=("$a"); fi
done
broken=0
checked=0
for md in "${files[@]}"; do
  [ -f "$md" ] || { echo "$md: no such file"; broken=$((broken + 1)); continue; }
  dir=$(dirname "$md")
  while IFS=$'\t' read -r line target; do
    case "$target" in [a-zA-Z]*:*) continue ;; esac
    checked=$((checked + 1))
    path=${target%%#*}
    anchor=""
    [[ "$target" == *"#"* ]] && anchor=${target#*#}
    if [ -z "$path" ]; then file=$md; else file=$dir/$path; fi
    if [ ! -e "$file" ]; then
      echo "$md:$line: broken link $target (no such file)"
      broken=$((broken + 1))
    elif [ -n "$anchor" ] && ! slugs "$file" | grep -qxF -- "$anchor"; then
      echo "$md:$line: broken link $target (no heading #$anchor in $file)"
      broken=$((broken + 1))
    fi
  done < <(awk '/^```/ {code = !code; next}
                !code {
                  s = $0
                  while (match(s, /\]\([^) ]+[) ]/)) { print NR "\t" substr(s, RSTART + 2, RLENGTH - 3); s = substr(s, RSTART + RLENGTH) }
                  s = $0
                  while (match(s, /src="[^"]+"/)) { print NR "\t" substr(s, RSTART + 5, RLENGTH - 6); s = substr(s, RSTART + RLENGTH) }
                }' "$md")
done
if [ "$checked" -eq 0 ]; then echo "no relative links found in: $*"; exit 1; fi
if [ "$broken" -gt 0 ]; then echo "$broken of $checked relative links are broken"; exit 1; fi
echo "$checked relative links checked, all resolve"
