# The two commands a user needs: `make demo` and `make test`.
BUILD_DIR ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: deps configure build test demo bench notebooks format lint clean

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD_DIR) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

demo: build
	bash scripts/demo.sh $(BUILD_DIR)

# Executes notebooks/*.ipynb headless on T2M_DATA (default: the committed
# sample) into runs/notebooks/ (executed copies and figures).
NOTEBOOK_DATA ?= $(CURDIR)/notebooks/sample
NOTEBOOK_OUT ?= $(CURDIR)/runs/notebooks
NOTEBOOKS ?= notebooks/*.ipynb
notebooks: deps
	mkdir -p $(NOTEBOOK_OUT)
	T2M_DATA=$(NOTEBOOK_DATA) T2M_FIGURES=$(NOTEBOOK_OUT) PYDEVD_DISABLE_FILE_VALIDATION=1 \
	  jupyter-nbconvert --to notebook --execute --output-dir $(NOTEBOOK_OUT) $(NOTEBOOKS)
	@echo "executed notebooks and figures: $(NOTEBOOK_OUT)/"

bench: build
	bash benchmarks/run_all.sh $(BUILD_DIR)

# Every C++ file in the repository, with .clang-format.
format:
	git ls-files '*.h' '*.cc' | xargs clang-format -i

# clang-format check and clang-tidy (.clang-tidy) over the whole build; CI runs it.
lint: build
	bash scripts/lint.sh $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR)
