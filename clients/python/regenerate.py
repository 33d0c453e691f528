"""Regenerates dpcap_client.generated from a dpcap server's OpenAPI document.

    python regenerate.py URL_OR_FILE [--output DIR]

URL_OR_FILE is a running server's /api/openapi.json (a server started with --token, so the
bearer scheme is in the document) or a saved copy. The generator is openapi-python-client,
pinned below; the suite (tests/tests/python_client.rs) runs this into a temporary folder and
fails on any difference from the committed package, so the client cannot drift from the API.
"""

import argparse
import shutil
import subprocess
import sys
import tempfile
import urllib.request
from pathlib import Path

GENERATOR_VERSION = "0.29.1"
HERE = Path(__file__).resolve().parent


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("document", help="the server's /api/openapi.json URL or a file")
    parser.add_argument("--output", type=Path, default=HERE / "dpcap_client" / "generated")
    args = parser.parse_args()
    import openapi_python_client

    if openapi_python_client.__version__ != GENERATOR_VERSION:
        sys.exit(
            f"openapi-python-client {openapi_python_client.__version__} is installed; the "
            f"committed client is from {GENERATOR_VERSION}: pip install "
            f"openapi-python-client=={GENERATOR_VERSION}"
        )
    with tempfile.TemporaryDirectory() as work:
        document = Path(work) / "openapi.json"
        if args.document.startswith(("http://", "https://")):
            with urllib.request.urlopen(args.document) as answer:
                document.write_bytes(answer.read())
        else:
            shutil.copyfile(args.document, document)
        generated = Path(work) / "generated"
        subprocess.run(
            [
                sys.executable, "-m", "openapi_python_client", "generate",
                "--path", str(document),
                "--output-path", str(generated),
                "--meta", "none",
                "--config", str(HERE / "openapi-python-client.yaml"),
            ],
            check=True,
        )
        if args.output.exists():
            shutil.rmtree(args.output)
        shutil.copytree(generated, args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
