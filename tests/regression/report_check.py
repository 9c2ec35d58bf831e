"""Checks a campaign's report.html without a browser: it parses as HTML, and every <img>
holds an embedded PNG that decodes (its signature and IHDR size). Prints the image count.
Usage: /usr/bin/python3 report_check.py REPORT.html"""
import base64
import struct
import sys
from html.parser import HTMLParser


class Images(HTMLParser):
    def __init__(self):
        super().__init__()
        self.sources = []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.sources.append(dict(attrs).get("src", ""))


def main():
    parser = Images()
    parser.feed(open(sys.argv[1]).read())
    if not parser.sources:
        sys.exit("FAIL: no image in the report")
    for src in parser.sources:
        prefix = "data:image/png;base64,"
        if not src.startswith(prefix):
            sys.exit(f"FAIL: an image is not embedded: {src[:60]}")
        png = base64.b64decode(src[len(prefix):], validate=True)
        if png[:8] != b"\x89PNG\r\n\x1a\n" or png[12:16] != b"IHDR":
            sys.exit("FAIL: an image is not a PNG")
        width, height = struct.unpack(">II", png[16:24])
        if width == 0 or height == 0:
            sys.exit("FAIL: an empty image")
    print(len(parser.sources))


if __name__ == "__main__":
    main()
