#!/usr/bin/python3
"""Checks the replay page's screenshots (tests/viewer/viewer_browser_test.sh).

    check_screenshots.py EARLY.png LATE.png

Each must show a scene, not a blank page: many distinct colours, and both
arms (pixels of the page's red and blue link colours, 0xc83a32 and 0x3a62c8,
lit). The two, 38 s apart in the match, must differ: scrubbing moved what is
drawn. Debian's python3-pil.
"""
import sys

from PIL import Image


def arm_pixels(img):
    red = blue = 0
    for r, g, b in img.getdata():
        if r > 120 and g < 90 and b < 80 and r > 2 * g:
            red += 1
        if b > 120 and r < 90 and g < 130 and b > 1.5 * g:
            blue += 1
    return red, blue


def main(early_path, late_path):
    # The 3-D view only: the text panel above (to 130 px) and the bar below
    # (86 px, with the timeline's coloured marks) are cut off.
    early = Image.open(early_path).convert('RGB')
    late = Image.open(late_path).convert('RGB')
    early = early.crop((0, 130, early.size[0], early.size[1] - 90))
    late = late.crop((0, 130, late.size[0], late.size[1] - 90))
    failures = []
    for name, img in (('early', early), ('late', late)):
        colours = len(set(img.getdata()))
        red, blue = arm_pixels(img)
        print(f'{name}: {img.size[0]}x{img.size[1]}, {colours} colours, '
              f'red arm {red} px, blue arm {blue} px')
        if colours < 300:
            failures.append(f'{name}: only {colours} colours: a blank or flat page')
        if red < 400 or blue < 400:
            failures.append(f'{name}: the arms are not drawn (red {red} px, blue {blue} px)')
    if early.size != late.size:
        failures.append('the screenshots differ in size')
    else:
        changed = sum(1 for a, b in zip(early.getdata(), late.getdata())
                      if sum(abs(x - y) for x, y in zip(a, b)) > 30)
        share = changed / (early.size[0] * early.size[1])
        print(f'changed between the two: {changed} px ({100 * share:.1f} %)')
        if share < 0.005:
            failures.append('scrubbing did not change what is drawn')
    for f in failures:
        print('check_screenshots: ' + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main(*sys.argv[1:3]))
