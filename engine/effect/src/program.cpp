#include "tessera/effect/program.hpp"

#include "tessera/core/hash.hpp"
#include "tessera/core/text.hpp"
#include "tessera/effect/glsl_preprocessor.hpp"
#include "tessera/effect/program_cache.hpp"

namespace tessera::effect {

using namespace describe;  // the descriptions this module builds from

gl::RasterState rasterState(const RenderState& state) {
    gl::RasterState r;
    switch (state.cull) {
        case CullMode::None: r.cullFace = GL_NONE; break;
        case CullMode::Back: r.cullFace = GL_BACK; break;
        case CullMode::Front: r.cullFace = GL_FRONT; break;
    }
    switch (state.depthTest) {
        case DepthTest::Off: r.depthFunc = GL_NONE; break;
        case DepthTest::Less: r.depthFunc = GL_LESS; break;
        case DepthTest::LessEqual: r.depthFunc = GL_LEQUAL; break;
        case DepthTest::Equal: r.depthFunc = GL_EQUAL; break;
        case DepthTest::Greater: r.depthFunc = GL_GREATER; break;
        case DepthTest::Always: r.depthFunc = GL_ALWAYS; break;
    }
    r.depthWrite = state.depthWrite;
    auto blend = [&](GLenum sourceColor, GLenum destinationColor, GLenum sourceAlpha, GLenum destinationAlpha) {
        r.blend = true;
        r.blendSourceColor = sourceColor;
        r.blendDestinationColor = destinationColor;
        r.blendSourceAlpha = sourceAlpha;
        r.blendDestinationAlpha = destinationAlpha;
    };
    switch (state.blend) {
        case BlendMode::Off: break;
        case BlendMode::Alpha: blend(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA); break;
        case BlendMode::Add: blend(GL_ONE, GL_ONE, GL_ONE, GL_ONE); break;
        case BlendMode::Multiply: blend(GL_DST_COLOR, GL_ZERO, GL_DST_COLOR, GL_ZERO); break;
        case BlendMode::Premultiplied: blend(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA); break;
    }
    r.polygonOffsetFactor = state.polygonOffsetFactor;
    r.polygonOffsetUnits = state.polygonOffsetUnits;
    r.wireframe = state.wireframe;
    r.colorWrite = state.colorWrite;
    r.depthClamp = state.depthClamp;
    r.alphaToCoverage = state.alphaToCoverage;
    return r;
}

gl::RasterState rasterOver(gl::RasterState base, const RenderStateOverride& over, bool depthOnly) {
    const gl::RasterState converted = rasterState(over.over(RenderState{}));
    if (over.cull) base.cullFace = converted.cullFace;
    if (over.depthClamp) base.depthClamp = converted.depthClamp;  // a depth-only variant must cover what the colour pass will
    if (depthOnly) return base;
    if (over.depthTest) base.depthFunc = converted.depthFunc;
    if (over.depthWrite) base.depthWrite = converted.depthWrite;
    if (over.blend) {
        base.blend = converted.blend;
        base.blendSourceColor = converted.blendSourceColor;
        base.blendDestinationColor = converted.blendDestinationColor;
        base.blendSourceAlpha = converted.blendSourceAlpha;
        base.blendDestinationAlpha = converted.blendDestinationAlpha;
    }
    if (over.polygonOffset) {
        base.polygonOffsetFactor = converted.polygonOffsetFactor;
        base.polygonOffsetUnits = converted.polygonOffsetUnits;
    }
    if (over.wireframe) base.wireframe = converted.wireframe;
    if (over.alphaToCoverage) base.alphaToCoverage = converted.alphaToCoverage;
    return base;
}

const char* glslTypeName(GLenum type) {
    switch (type) {
        case GL_FLOAT: return "float";
        case GL_FLOAT_VEC2: return "vec2";
        case GL_FLOAT_VEC3: return "vec3";
        case GL_FLOAT_VEC4: return "vec4";
        case GL_INT: return "int";
        case GL_UNSIGNED_INT: return "uint";
        case GL_BOOL: return "bool";
        case GL_FLOAT_MAT4: return "mat4";
        case GL_FLOAT_MAT3: return "mat3";
        case GL_SAMPLER_2D: return "sampler2D";
        case GL_SAMPLER_CUBE: return "samplerCube";
        case GL_SAMPLER_2D_SHADOW: return "sampler2DShadow";
        case GL_SAMPLER_CUBE_SHADOW: return "samplerCubeShadow";
        case GL_SAMPLER_2D_ARRAY: return "sampler2DArray";
        case GL_IMAGE_2D: return "image2D";
        default: return "another type";
    }
}

namespace {

GLenum stageEnum(Stage stage) {
    switch (stage) {
        case Stage::Vertex: return GL_VERTEX_SHADER;
        case Stage::TessControl: return GL_TESS_CONTROL_SHADER;
        case Stage::TessEvaluation: return GL_TESS_EVALUATION_SHADER;
        case Stage::Geometry: return GL_GEOMETRY_SHADER;
        case Stage::Fragment: return GL_FRAGMENT_SHADER;
        case Stage::Compute: return GL_COMPUTE_SHADER;
    }
    return GL_VERTEX_SHADER;
}

bool typeMatches(ParamType declared, GLenum actual) {
    switch (declared) {
        case ParamType::Float: return actual == GL_FLOAT;
        case ParamType::Int: return actual == GL_INT || actual == GL_UNSIGNED_INT;
        case ParamType::Bool: return actual == GL_BOOL || actual == GL_INT || actual == GL_UNSIGNED_INT;
        case ParamType::Vec2: return actual == GL_FLOAT_VEC2;
        case ParamType::Vec3: return actual == GL_FLOAT_VEC3;
        case ParamType::Vec4: return actual == GL_FLOAT_VEC4;
        case ParamType::Color: return actual == GL_FLOAT_VEC3 || actual == GL_FLOAT_VEC4;
        case ParamType::Mat4: return actual == GL_FLOAT_MAT4;
        case ParamType::Texture2D: return actual == GL_SAMPLER_2D;
        case ParamType::TextureCube: return actual == GL_SAMPLER_CUBE;
    }
    return false;
}

bool isEngineBlock(const std::string& name) {
    return name == "Frame" || name == "Lights" || name == "Object" || name == "Shadow";
}

}  // namespace

namespace {

struct PreparedStage {
    Stage stage;
    const StageRef* ref;
    ShaderSource source;
};

// Preprocesses every stage first: the cache key is the text the driver would compile.
std::vector<PreparedStage> prepareStages(const VariantDesc& variant, const PreprocessOptions& pre, const asset::AssetRoots& roots,
                                         Diagnostics& d) {
    std::vector<PreparedStage> out;
    const bool hasTess = variant.stages[static_cast<std::size_t>(Stage::TessEvaluation)].has_value();
    for (std::size_t s = 0; s < kStageCount; ++s) {
        const auto& ref = variant.stages[s];
        if (!ref) continue;
        const Stage stage = static_cast<Stage>(s);
        // The last vertex-processing stage projects (tessera_emitPosition); earlier ones pass world space on.
        PreprocessOptions stageOptions = pre;
        if (stage == (hasTess ? Stage::TessEvaluation : Stage::Vertex)) stageOptions.defines.push_back({"TESSERA_LAST_VERTEX_STAGE", "1", {}});
        auto source = preprocessShader(*ref, stage, stageOptions, roots);
        d.append(source.diagnostics());  // errors, or warnings (a loop with no bound)
        if (!source) continue;
        out.push_back({stage, &*ref, source.take()});
    }
    return out;
}

bool compileAndLink(CompiledProgram& out, const std::vector<PreparedStage>& stages, const asset::AssetRoots& roots,
                    const BuildOptions& options, const SourcePos& effectPos, Diagnostics& d) {
    std::vector<gl::Shader> shaders;
    for (const PreparedStage& p : stages) {
        gl::Shader shader(options.label + " " + stageKey(p.stage), stageEnum(p.stage));
        std::string log;
        const bool ok = shader.compile(p.source.text, log);
        if (!log.empty()) {
            Diagnostics mapped = mapCompilerLog(log, p.source, roots, p.ref->pos.known() ? p.ref->pos : effectPos);
            for (Diagnostic& m : mapped.items())
                if (m.severity == Severity::Error || !ok) d.add(m);
        }
        if (!ok && !d.hasErrors()) d.error(p.ref->pos, std::string(stageKey(p.stage)) + " stage failed to compile");
        out.program.attach(shader);
        shaders.push_back(std::move(shader));
    }
    if (d.hasErrors()) return false;
    // Asked for before linking: without the hint a driver may not keep what glGetProgramBinary returns.
    if (options.cache && options.cache->enabled()) out.program.makeBinaryRetrievable();
    std::string log;
    if (!out.program.link(log)) {
        d.error(effectPos, std::string("pass '") + passKey(out.variant.pass) + "' failed to link: " + log);
        return false;
    }
    return true;
}

bool linkFromCache(CompiledProgram& out, ProgramCache& cache) {
    const auto binary = cache.load(out.cacheKey);
    if (!binary) return false;
    if (!out.program.loadBinary(binary->format, binary->data)) {
        cache.reject(out.cacheKey);  // a driver update or a foreign file: rebuild from source
        return false;
    }
    return true;
}

void storeInCache(const CompiledProgram& out, ProgramCache& cache) {
    GLenum format = 0;
    ProgramBinary binary;
    binary.data = out.program.binary(format);
    if (binary.data.empty()) return;
    binary.format = format;
    (void)cache.store(out.cacheKey, binary);
}

void bindEngineBlocks(CompiledProgram& out, const std::vector<PreparedStage>& stages) {
    out.interface = gl::reflect(out.program);
    for (const BlockInfo& b : out.interface.blocks) {
        int binding = -1;
        if (b.name == "Frame") binding = block::kFrame;
        else if (b.name == "Lights") binding = block::kLights;
        else if (b.name == "Object") binding = block::kObject;
        else if (b.name == "Material") binding = block::kMaterial;
        else if (b.name == "Shadow") binding = block::kShadow;
        if (binding >= 0) out.program.bindUniformBlock(static_cast<GLuint>(b.index), static_cast<GLuint>(binding));
    }
    for (const UniformInfo& u : out.interface.uniforms)
        for (const PreparedStage& p : stages) {
            const SourcePos pos = p.source.findUniformDeclaration(u.name);
            if (pos.known()) {
                out.uniformDeclarations.emplace_back(u.name, pos);
                break;
            }
        }
}

}  // namespace

Result<CompiledProgram> buildProgram(const VariantDesc& variant, const asset::AssetRoots& roots, const BuildOptions& options,
                                     const SourcePos& effectPos) {
    Diagnostics d;
    CompiledProgram out;
    out.variant = variant;
    out.raster = rasterState(variant.state);
    PreprocessOptions pre;
    pre.defines = variant.defines;
    pre.defines.insert(pre.defines.end(), options.extraDefines.begin(), options.extraDefines.end());
    pre.prelude = options.prelude;
    if (variant.needsViewportLayer) {
        if (!options.viewportLayerSupported) {
            d.error(effectPos, std::string("pass '") + passKey(variant.pass) +
                                   "' needs GL_ARB_shader_viewport_layer_array, which this renderer lacks");
            return d;
        }
        pre.extensions.push_back("GL_ARB_shader_viewport_layer_array");
    }
    const std::vector<PreparedStage> stages = prepareStages(variant, pre, roots, d);
    if (d.hasErrors()) return d;
    for (const PreparedStage& p : stages) {
        out.dependencies.insert(p.source.dependencies.begin(), p.source.dependencies.end());
        hashCombine(out.sourceHash, static_cast<std::size_t>(p.stage));
        hashCombine(out.sourceHash, std::hash<std::string>{}(p.source.text));
    }
    if (options.reusable && options.reusable(out.sourceHash, out.raster)) {
        out.reused = true;
        return Result<CompiledProgram>(std::move(out), std::move(d));
    }
    out.program = gl::Program(options.label);
    ProgramCache* cache = options.cache && options.cache->enabled() ? options.cache : nullptr;
    if (cache) {
        std::vector<std::pair<int, std::string>> texts;
        for (const PreparedStage& p : stages) texts.emplace_back(static_cast<int>(p.stage), p.source.text);
        out.cacheKey = cache->key(texts);
        out.fromCache = linkFromCache(out, *cache);
    }
    if (!out.fromCache) {
        if (cache) out.program = gl::Program(options.label);  // a refused binary may leave the object unusable
        if (!compileAndLink(out, stages, roots, options, effectPos, d)) return d;
        if (cache) storeInCache(out, *cache);
    }
    bindEngineBlocks(out, stages);
    return Result<CompiledProgram>(std::move(out), std::move(d));  // with its warnings (compiler, unbounded loops)
}

void checkContract(const EffectDesc& effect, const CompiledProgram& program, Diagnostics& d, bool reportUnused) {
    const ProgramInterface& api = program.interface;
    const BlockInfo* material = api.block("Material");
    auto declaredAt = [&](const std::string& name) {
        for (const auto& [n, pos] : program.uniformDeclarations)
            if (n == name) return pos;
        return SourcePos{};
    };
    for (const UniformInfo& u : api.uniforms) {
        // The engine's own, and built-ins a driver lists as uniforms (Mesa: gl_NumSamples).
        if (startsWith(u.name, "tessera_") || startsWith(u.name, "gl_")) continue;
        const bool inMaterial = material && u.blockIndex == material->index;
        if (u.blockIndex >= 0 && !inMaterial) {
            bool engine = false;
            for (const BlockInfo& b : api.blocks) engine = engine || (b.index == u.blockIndex && isEngineBlock(b.name));
            if (engine) continue;
        }
        const ParameterDesc* p = effect.parameter(u.name);
        const SourcePos glslPos = declaredAt(u.name);
        if (!p || !p->define.empty()) {
            Diagnostic diag{Severity::Error, glslPos.known() ? glslPos : effect.pos,
                            "the program uses " + std::string(glslTypeName(u.type)) + " '" + u.name +
                                "', which the effect does not declare in 'parameters'",
                            {effect.pos},
                            {}};
            if (u.blockIndex < 0 && !isTexture(p ? p->type : ParamType::Float) && u.type != GL_SAMPLER_2D && u.type != GL_SAMPLER_CUBE)
                diag.message += " (plain uniforms must live in the 'Material' block)";
            d.add(diag);
            continue;
        }
        if (typeMatches(p->type, u.type) && (p->arraySize > 0 ? p->arraySize : 1) != u.arraySize) {
            d.add({Severity::Error, p->pos,
                   "parameter '" + u.name + "' is declared with " + std::to_string(std::max(1, p->arraySize)) +
                       " element(s) but the program's has " + std::to_string(u.arraySize),
                   {glslPos},
                   {}});
        }
        if (!typeMatches(p->type, u.type)) {
            d.add({Severity::Error, p->pos,
                   "parameter '" + u.name + "' is declared as " + paramTypeKey(p->type) + " but the program declares it as " +
                       glslTypeName(u.type),
                   {glslPos},
                   {}});
        }
        if (!isTexture(p->type) && !inMaterial)
            d.add({Severity::Error, glslPos.known() ? glslPos : p->pos,
                   "parameter '" + u.name + "' must be a member of the 'Material' uniform block", {p->pos}, {}});
    }
    if (!reportUnused) return;
    for (const ParameterDesc& p : effect.parameters) {
        if (!p.define.empty() || !p.usedWhen.empty()) continue;  // switches, and what only some permutations read
        if (!api.uniform(p.name))
            d.add({Severity::Warning, p.pos, std::string("parameter '") + p.name + "' is declared but the " + passKey(program.variant.pass) +
                                                  " program does not use it",
                   {},
                   {}});
    }
}

}  // namespace tessera::effect
