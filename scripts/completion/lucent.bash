# SPDX-License-Identifier: MIT
# Bash completion of lucent(1): subcommands, their flags, the values of the flags that take a
# name, and files of the kinds each argument reads. Installed as
# share/bash-completion/completions/lucent.
_lucent() {
    local cur prev words cword
    _init_completion 2>/dev/null || {
        cur=${COMP_WORDS[COMP_CWORD]}
        prev=${COMP_WORDS[COMP_CWORD - 1]}
        words=("${COMP_WORDS[@]}")
        cword=$COMP_CWORD
    }
    local commands="render info explain compare tonemap merge"
    local image="--width --height --max-depth --accel --spp --sampler --seed --filter
        --filter-radius --adaptive --max-spp --integrator --clamp --nff-colors --light-radius
        --polygon-test"
    local tone="--tonemap --exposure --auto-exposure --jpeg-quality --bit-depth --key --white
        --display-max --phi --epsilon"
    local command="" i
    for ((i = 1; i < cword; i++)); do
        case ${words[i]} in
            render | info | explain | compare | tonemap | merge)
                command=${words[i]}
                break
                ;;
        esac
    done

    case $prev in
        --accel) COMPREPLY=($(compgen -W "bvh embree linear" -- "$cur")); return ;;
        --sampler) COMPREPLY=($(compgen -W "sobol stratified independent" -- "$cur")); return ;;
        --filter) COMPREPLY=($(compgen -W "box tent gaussian mitchell" -- "$cur")); return ;;
        --integrator) COMPREPLY=($(compgen -W "whitted path" -- "$cur")); return ;;
        --nff-colors) COMPREPLY=($(compgen -W "srgb linear" -- "$cur")); return ;;
        --polygon-test) COMPREPLY=($(compgen -W "crossings angle_sum" -- "$cur")); return ;;
        --split) COMPREPLY=($(compgen -W "tiles samples" -- "$cur")); return ;;
        --bit-depth) COMPREPLY=($(compgen -W "8 16" -- "$cur")); return ;;
        --tonemap)
            COMPREPLY=($(compgen -W "clamp reinhard reinhard-local ward aces khronos-neutral" -- "$cur"))
            return
            ;;
        --aov)
            COMPREPLY=($(compgen -W "depth normal albedo object material hits ray_depth bvh_nodes acne" -- "$cur"))
            return
            ;;
        -o | --output | --stats | --svg | --json)
            COMPREPLY=($(compgen -f -- "$cur"))
            return
            ;;
        --width | --height | --max-depth | --spp | --seed | --filter-radius | --adaptive | \
            --max-spp | --clamp | --light-radius | --threads | --exposure | --jpeg-quality | \
            --key | --white | --display-max | --phi | --epsilon | --part | --time-limit | \
            --max-memory | --pixel | --sample | --max-rmse)
            return
            ;;
    esac

    local flags="" files=""
    case $command in
        "") COMPREPLY=($(compgen -W "$commands --help --version" -- "$cur")); return ;;
        render)
            flags="-o --output $image --threads $tone --stats --aov --part --split --resume
                --time-limit -q --quiet --max-memory --help"
            files='@(nff|yaml|yml|obj|ply|stl|gltf|glb)'
            ;;
        info) flags="--max-memory --help"; files='@(nff|yaml|yml|obj|ply|stl|gltf|glb)' ;;
        explain)
            flags="--pixel --sample --json --svg $image --help"
            files='@(nff|yaml|yml|obj|ply|stl|gltf|glb)'
            ;;
        compare) flags="-o --output --max-rmse --json --help"; files='@(png|ppm|pfm|exr)' ;;
        tonemap) flags="-o --output $tone --help"; files='@(exr|pfm)' ;;
        merge) flags="-o --output --preview -q --quiet $tone --help"; files='@(exr)' ;;
    esac
    if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W "$flags" -- "$cur"))
    else
        COMPREPLY=($(compgen -f -X "!*.$files" -- "$cur") $(compgen -d -- "$cur"))
    fi
}
complete -F _lucent lucent
