#include "compiler/dot.h"

#include <charconv>
#include <map>
#include <vector>

namespace shadetree::sl {

namespace {

// The colours of Aqsis's parse-tree viewer, so the two pictures read alike.
constexpr const char* kFunctionColor = "#FF7070";
constexpr const char* kBuiltinCallColor = "#F0A0A0";
constexpr const char* kUserCallColor = "#F0C0C0";
constexpr const char* kVariableColor = "#C0C0F0";
constexpr const char* kAssignColor = "#7070FF";
constexpr const char* kOperatorColor = "#E0C080";
constexpr const char* kConstantColor = "#CCCCCC";
constexpr const char* kStatementColor = "#80E080";
constexpr const char* kCastColor = "#E080A0";

// Escapes text for a quoted DOT string (the quotes are the caller's).
std::string escapeText(std::string_view text, bool record) {
    std::string out;
    for (char c : text) {
        if (c == '\n') { out += "\\n"; continue; }
        // A lone backslash would start a label escape such as \N or \l.
        if (c == '"' || c == '\\') out += '\\';
        else if (record && (c == '{' || c == '}' || c == '|' || c == '<' || c == '>')) out += '\\';
        out += c;
    }
    return out;
}

// Shortest text that reads back as the same double: stable across platforms.
std::string number(double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

// A string literal as the shader's author would write it, escapes and all.
std::string rslString(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\t': out += "\\t"; break;
            case '\r': out += "\\r"; break;
            default:
                if (c < 0x20 || c == 0x7f) {
                    const char oct[] = {'\\', char('0' + (c >> 6)), char('0' + ((c >> 3) & 7)),
                                        char('0' + (c & 7)), 0};
                    out += oct;
                } else {
                    out += char(c);
                }
        }
    }
    return out + "\"";
}

std::string typeLabel(Type t) { return t.isError() ? "?" : typeName(t); }

std::string declLabel(const Symbol& s) {
    std::string out;
    if (s.kind == SymbolKind::Extern) out += "extern ";
    if (s.isOutput) out += "output ";
    if (s.explicitVariability) out += std::string(variabilityName(s.variability)) + " ";
    return out + typeLabel(s.type) + " " + s.name;
}

class Writer {
public:
    std::string run(const FunctionDecl& shader) {
        function(shader);
        // The top-level functions the shader calls, in the order first called
        // (calls_ grows while this runs: callees call further functions).
        for (size_t i = 0; i < calls_.size(); ++i) {
            const FunctionDecl* f = calls_[i].second;
            if (!f->parent && !ids_.count(f)) function(*f);
        }
        for (const auto& [call, f] : calls_)
            if (ids_.count(f)) edge(ids_[f], call, "style=dashed, arrowhead=empty, color=\"#A04040\"");
        return "digraph " + dotQuote(shader.name) + " {\n"
               "  rankdir=BT;\n"  // operands below their consumers: the result on top, as Cook drew it
               "  ordering=in;\n"  // operands left to right in source order (a - b is not b - a)
               "  node [style=filled, fontname=\"Helvetica\", fontsize=11];\n"
               "  edge [arrowsize=0.6];\n" +
               nodes_ +
               // Edges come after every cluster: an edge inside a cluster would
               // make its far end a member of that cluster.
               edges_ + "}\n";
    }

private:
    std::string nodes_, edges_;
    int counter_ = 0;
    int depth_ = 1;  // indentation of nodes_ (clusters nest)
    std::map<const FunctionDecl*, std::string> ids_;  // looked up only, never iterated
    std::vector<std::pair<std::string, const FunctionDecl*>> calls_;  // call node, callee

    std::string indent() const { return std::string(2 * depth_, ' '); }

    std::string newId(char prefix) { return prefix + std::to_string(++counter_); }

    // A node with a plain (non-record) label; returns its name.
    std::string node(char prefix, const std::string& label, const char* color,
                     const char* shape = "ellipse", const char* extra = "") {
        std::string id = newId(prefix);
        nodes_ += indent() + id + " [label=" + dotQuote(label) + ", shape=" + shape +
                  ", fillcolor=\"" + color + "\"" + extra + "];\n";
        return id;
    }

    // A record: a title over one field per part, each a port `p<i>` its part flows into.
    void record(const std::string& id, const std::string& title, const std::vector<std::string>& fields,
                const char* color) {
        std::string label = "{" + escapeText(title, true);
        if (!fields.empty()) {
            label += "|{";
            for (size_t i = 0; i < fields.size(); ++i)
                label += (i ? "|<p" : "<p") + std::to_string(i) + ">" + escapeText(fields[i], true);
            label += "}";
        }
        nodes_ += indent() + id + " [label=\"" + label + "}\", shape=record, fillcolor=\"" + color + "\"];\n";
    }

    static std::string port(const std::string& id, size_t i) { return id + ":p" + std::to_string(i); }

    void edge(const std::string& from, const std::string& to, const std::string& attrs = "") {
        edges_ += "  " + from + " -> " + to + (attrs.empty() ? "" : " [" + attrs + "]") + ";\n";
    }

    // Emits e's tree and feeds its value into `consumer`.
    void feed(const Expr* e, const std::string& consumer) {
        if (e) edge(expr(*e), consumer);
    }

    // Emits e's tree; returns the node that carries its value. `written`: e is
    // an assignment's target.
    std::string expr(const Expr& e, bool written = false) {
        switch (e.kind) {
            case ExprKind::FloatLiteral:
                return node('e', number(e.as<FloatLiteralExpr>()->value), kConstantColor);
            case ExprKind::StringLiteral:
                return node('e', rslString(e.as<StringLiteralExpr>()->value), kConstantColor);
            case ExprKind::Identifier: {
                auto* x = e.as<IdentifierExpr>();
                const char* color = written ? kAssignColor : x->symbol ? kVariableColor : kConstantColor;
                return node('e', x->name, color);
            }
            case ExprKind::Index: {
                auto* x = e.as<IndexExpr>();
                std::string id = node('e', "[ ]", kOperatorColor, "box");
                if (x->base) edge(expr(*x->base, written), id);
                feed(x->index.get(), id);
                return id;
            }
            case ExprKind::Call: {
                auto* x = e.as<CallExpr>();
                std::string id = node('e', x->name, x->function ? kUserCallColor : kBuiltinCallColor, "box");
                if (x->function) calls_.emplace_back(id, x->function);
                for (const ExprPtr& a : x->args) feed(a.get(), id);
                return id;
            }
            case ExprKind::Unary: {
                auto* x = e.as<UnaryExpr>();
                std::string id = node('e', unaryOpText(x->op), kOperatorColor, "box");
                feed(x->operand.get(), id);
                return id;
            }
            case ExprKind::Binary: {
                auto* x = e.as<BinaryExpr>();
                // `.` and `^` alone are too small to see.
                const char* label = x->op == BinaryOp::Dot     ? "dot ."
                                    : x->op == BinaryOp::Cross ? "cross ^"
                                                               : binaryOpText(x->op);
                std::string id = node('e', label, kOperatorColor, "box");
                feed(x->lhs.get(), id);
                feed(x->rhs.get(), id);
                return id;
            }
            case ExprKind::Assign: {
                // value -> `=` -> variable: the variable then carries the value on.
                auto* x = e.as<AssignExpr>();
                std::string id = node('e', assignOpText(x->op), kAssignColor, "box");
                feed(x->value.get(), id);
                if (!x->target) return id;
                std::string target = expr(*x->target, true);
                edge(id, target, "style=bold");
                return target;
            }
            case ExprKind::Ternary: {
                auto* x = e.as<TernaryExpr>();
                std::string id = node('e', "? :", kOperatorColor, "box");
                feed(x->cond.get(), id);
                feed(x->thenExpr.get(), id);
                feed(x->elseExpr.get(), id);
                return id;
            }
            case ExprKind::Tuple: {
                std::string id = node('e', typeLabel(e.type) + " (...)", kOperatorColor, "box");
                for (const ExprPtr& el : e.as<TupleExpr>()->elements) feed(el.get(), id);
                return id;
            }
            case ExprKind::ArrayInit: {
                std::string id = node('e', typeLabel(e.type) + " {...}", kOperatorColor, "box");
                for (const ExprPtr& el : e.as<ArrayInitExpr>()->elements) feed(el.get(), id);
                return id;
            }
            case ExprKind::Cast: {
                auto* x = e.as<CastExpr>();
                std::string label = baseTypeName(x->target);
                if (!x->space.empty()) label += "\n" + rslString(x->space);
                std::string id = node('e', label, kCastColor, "box");
                feed(x->operand.get(), id);
                return id;
            }
            case ExprKind::Convert: {
                // Implicit: dashed, so it reads as the checker's and not the author's.
                auto* x = e.as<ConvertExpr>();
                std::string from = x->operand ? typeLabel(x->operand->type) : "?";
                std::string id = node('e', from + " -> " + typeLabel(e.type), kCastColor, "box",
                                      ", style=\"filled,dashed\"");
                feed(x->operand.get(), id);
                return id;
            }
        }
        return node('e', "?", kConstantColor);
    }

    // A statement whose parts flow into the fields of one record node.
    struct Part {
        std::string field;
        const Expr* expr = nullptr;
        const Stmt* stmt = nullptr;
    };
    void construct(const std::string& title, const std::vector<Part>& parts, const std::string& consumer) {
        std::vector<std::string> fields;
        for (const Part& p : parts)
            if (p.expr || p.stmt) fields.push_back(p.field);
        std::string id = newId('s');
        record(id, title, fields, kStatementColor);
        size_t i = 0;
        for (const Part& p : parts) {
            if (p.expr) feed(p.expr, port(id, i++));
            else if (p.stmt) stmt(*p.stmt, port(id, i++));
        }
        edge(id, consumer);
    }

    void stmt(const Stmt& s, const std::string& consumer) {
        switch (s.kind) {
            case StmtKind::Block:
                // A block is only grouping: its statements feed the consumer in turn.
                for (const StmtPtr& b : s.as<BlockStmt>()->body)
                    if (b) stmt(*b, consumer);
                return;
            case StmtKind::Expression:
                feed(s.as<ExprStmt>()->expr.get(), consumer);
                return;
            case StmtKind::VarDecl:
                for (const VarDecl& v : s.as<VarDeclStmt>()->vars) {
                    std::string id = node('s', v.symbol ? declLabel(*v.symbol) : "?", kAssignColor, "box");
                    feed(v.init.get(), id);
                    edge(id, consumer);
                }
                return;
            case StmtKind::If: {
                auto* x = s.as<IfStmt>();
                construct("IF", {{"cond", x->cond.get()}, {"then", nullptr, x->thenStmt.get()},
                                 {"else", nullptr, x->elseStmt.get()}},
                          consumer);
                return;
            }
            case StmtKind::While: {
                auto* x = s.as<WhileStmt>();
                construct("WHILE", {{"cond", x->cond.get()}, {"body", nullptr, x->body.get()}}, consumer);
                return;
            }
            case StmtKind::For: {
                auto* x = s.as<ForStmt>();
                construct("FOR", {{"init", nullptr, x->init.get()}, {"cond", x->cond.get()},
                                  {"step", x->step.get()}, {"body", nullptr, x->body.get()}},
                          consumer);
                return;
            }
            case StmtKind::Break:
            case StmtKind::Continue: {
                auto* x = static_cast<const LoopControlStmt*>(&s);
                std::string label = s.kind == StmtKind::Break ? "break" : "continue";
                if (x->levels != 1) label += " " + std::to_string(x->levels);
                edge(node('s', label, kStatementColor, "box"), consumer);
                return;
            }
            case StmtKind::Return: {
                std::string id = node('s', "return", kStatementColor, "box");
                feed(s.as<ReturnStmt>()->value.get(), id);
                edge(id, consumer);
                return;
            }
            case StmtKind::Illuminance: {
                // check() tells the arguments apart; the rest are "name", value pairs.
                auto* x = s.as<IlluminanceStmt>();
                std::vector<Part> parts;
                for (size_t i = 0; i < x->args.size(); ++i) {
                    const Expr* a = x->args[i].get();
                    const char* role = a == x->category ? "category" : a == x->position ? "P"
                                       : a == x->axis   ? "axis"     : a == x->angle    ? "angle"
                                       : i >= x->firstMessageArg && x->position ? "message" : "arg";
                    parts.push_back({role, a});
                }
                parts.push_back({"body", nullptr, x->body.get()});
                construct("ILLUMINANCE", parts, consumer);
                return;
            }
            case StmtKind::Illuminate: {
                auto* x = s.as<IlluminateStmt>();
                construct("ILLUMINATE", {{"P", x->position.get()}, {"axis", x->axis.get()},
                                         {"angle", x->angle.get()}, {"body", nullptr, x->body.get()}},
                          consumer);
                return;
            }
            case StmtKind::Solar: {
                auto* x = s.as<SolarStmt>();
                construct("SOLAR", {{"axis", x->axis.get()}, {"angle", x->angle.get()},
                                    {"body", nullptr, x->body.get()}},
                          consumer);
                return;
            }
            case StmtKind::Gather: {
                auto* x = s.as<GatherStmt>();
                static const char* roles[] = {"category", "P", "dir", "angle", "samples"};
                std::vector<Part> parts;
                for (size_t i = 0; i < x->args.size(); ++i)
                    parts.push_back({i < 5 ? roles[i] : "message", x->args[i].get()});
                parts.push_back({"body", nullptr, x->body.get()});
                parts.push_back({"else", nullptr, x->elseBody.get()});
                construct("GATHER", parts, consumer);
                return;
            }
            case StmtKind::FunctionDef:
                // A definition computes nothing where it stands: its cluster
                // nests in the enclosing one, and its calls link to it.
                if (const FunctionDecl* f = s.as<FunctionDefStmt>()->function.get()) function(*f);
                return;
            case StmtKind::Empty:
                return;
        }
    }

    // A cluster holding the function's record node (its parameters, then its
    // body) and every tree that flows into it.
    void function(const FunctionDecl& f) {
        const std::string id = ids_[&f] = newId('f');
        nodes_ += indent() + "subgraph cluster_" + id + " {\n";
        ++depth_;
        nodes_ += indent() + "style=\"rounded\"; color=\"#909090\";\n";
        std::string title = (f.isShader ? std::string(shaderTypeName(f.shaderType)) : typeLabel(f.returnType)) +
                            " " + f.name;
        std::vector<std::string> fields;
        for (const VarDecl& p : f.params) fields.push_back(p.symbol ? declLabel(*p.symbol) : "?");
        fields.push_back("body");
        record(id, title, fields, kFunctionColor);
        for (size_t i = 0; i < f.params.size(); ++i) feed(f.params[i].init.get(), port(id, i));
        if (f.body) stmt(*f.body, port(id, f.params.size()));
        --depth_;
        nodes_ += indent() + "}\n";
    }
};

}  // namespace

std::string dotQuote(std::string_view text, bool record) { return "\"" + escapeText(text, record) + "\""; }

std::string shadeTreeDot(const FunctionDecl& shader) { return Writer().run(shader); }

}  // namespace shadetree::sl
