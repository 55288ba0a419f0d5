#include "tauguard/apps/tauguard-mcu-stack/disassembly_frames.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <vector>

namespace tauguard::replay::stack {

namespace {

const std::set<std::string> kConditions = {"eq", "ne", "cs", "hs", "cc", "lo", "mi", "pl", "vs",
                                           "vc", "hi", "ls", "ge", "lt", "gt", "le", "al"};

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// The mnemonic without .n/.w and, for branches, the condition: "blt.n" -> "b", "bls" -> "b",
// "bl" -> "bl", "bxeq" -> "bx".
std::string branch_kind(std::string m) {
  if (const std::size_t dot = m.find('.'); dot != std::string::npos) m.erase(dot);
  if (m == "bl" || m == "blx" || m == "bx" || m == "b" || m == "cbz" || m == "cbnz") return m;
  for (const char* base : {"blx", "bl", "bx", "b"}) {
    const std::string b(base);
    if (m.rfind(b, 0) == 0 && kConditions.count(m.substr(b.size())) != 0) return b;
  }
  return "";
}

std::string base_mnemonic(std::string m) {
  if (const std::size_t dot = m.find('.'); dot != std::string::npos) m.erase(dot);
  return m;
}

// Registers in "{r4, r5, lr}" or "{d8-d15}", in bytes (s: 4, d: 8, core registers: 4).
std::uint32_t register_list_bytes(const std::string& operands) {
  const std::size_t open = operands.find('{'), close = operands.find('}');
  if (open == std::string::npos || close == std::string::npos) return 0;
  std::uint32_t bytes = 0;
  const std::string list = operands.substr(open + 1, close - open - 1);
  // The number at the end of a register name ("d8" -> 8); -1 for a name without one ("lr").
  const auto number = [](const std::string& reg) {
    const std::size_t d = reg.find_first_of("0123456789");
    return d == std::string::npos ? -1L : std::stol(reg.substr(d));
  };
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t comma = list.find(',', start);
    if (comma == std::string::npos) comma = list.size();
    const std::string item = trim(list.substr(start, comma - start));
    start = comma + 1;
    if (item.empty()) continue;
    const std::uint32_t size = item.front() == 'd' ? 8 : 4;
    std::uint32_t count = 1;
    if (const std::size_t dash = item.find('-'); dash != std::string::npos) {
      const long first = number(item.substr(0, dash)), last = number(item.substr(dash + 1));
      if (first >= 0 && last >= first) count = static_cast<std::uint32_t>(last - first + 1);
    }
    bytes += size * count;
  }
  return bytes;
}

std::string first_operand(const std::string& operands) { return trim(operands.substr(0, operands.find(','))); }

// The value of the first "#N" (decimal, as objdump prints immediates), or nullopt.
bool immediate(const std::string& operands, long& value) {
  const std::size_t hash = operands.find('#');
  if (hash == std::string::npos) return false;
  const char* begin = operands.c_str() + hash + 1;
  char* end = nullptr;
  value = std::strtol(begin, &end, 10);
  return end != begin;
}

bool parse_hex(const std::string& text, std::uint32_t& value) {
  if (text.empty() || text.find_first_not_of("0123456789abcdef") != std::string::npos) return false;
  value = static_cast<std::uint32_t>(std::stoul(text, nullptr, 16));
  return true;
}

// A branch operand "3026c <__udivmoddi4>" or "301ee <__aeabi_ldivmod+0x22>": the address and
// the symbol objdump names; false for a register operand.
bool parse_target(const std::string& operand, std::uint32_t& address, std::string& symbol) {
  const std::size_t open = operand.find(" <");
  const std::size_t close = operand.find('>', open == std::string::npos ? 0 : open);
  if (open == std::string::npos || close == std::string::npos || !parse_hex(operand.substr(0, open), address)) return false;
  symbol = operand.substr(open + 2, close - open - 2);
  if (const std::size_t plus = symbol.find("+0x"); plus != std::string::npos) symbol.erase(plus);
  return !symbol.empty();
}

struct Insn {
  std::string address, mnemonic, operands;
};

// A mnemonic as objdump prints an instruction; data it decodes as text ("TGRIN...") or
// directives (".word") are not.
bool is_instruction(const std::string& m) {
  if (m.empty() || m == "nop" || m.front() < 'a' || m.front() > 'z' || m.back() == '.') return false;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const char c = m[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || (c == '.' && m[i - 1] != '.');
    if (!ok) return false;
  }
  return true;
}

// Function starts by address, to name a branch target by where it lands: objdump may print
// another symbol at that address (an absolute one such as __stack_size__).
using Starts = std::map<std::uint32_t, std::string>;

void analyse(Function& f, std::uint32_t begin, std::uint32_t end, const std::vector<Insn>& insns,
             const std::string& next_function, const Starts& starts) {
  const Insn* last = nullptr;
  for (const Insn& i : insns) {
    const std::string text = i.address + ": " + i.mnemonic + " " + i.operands;
    const std::string kind = branch_kind(i.mnemonic);
    const std::string m = base_mnemonic(i.mnemonic);
    const std::string op0 = first_operand(i.operands);
    if (!is_instruction(i.mnemonic)) continue;
    last = &i;
    if (!kind.empty()) {
      const std::string where = kind == "cbz" || kind == "cbnz" ? trim(i.operands.substr(i.operands.find(',') + 1)) : i.operands;
      std::uint32_t to = 0;
      std::string name;
      if (parse_target(where, to, name)) {
        if (to >= begin && to < end) continue;  // inside this function
        const auto s = starts.find(to);
        f.callees.insert(s != starts.end() ? s->second : name);
      } else if (!(kind == "bx" && op0 == "lr")) {
        f.indirect_calls.push_back(text);
      }
      continue;
    }
    if (op0 == "pc" && m.rfind("ldr", 0) == 0 && i.operands.find("[sp], #") != std::string::npos) continue;  // a pop into pc: return
    if (op0 == "pc" && (m.rfind("mov", 0) == 0 || m.rfind("ldr", 0) == 0 || m.rfind("add", 0) == 0)) {
      f.indirect_calls.push_back(text);
      continue;
    }
    const bool writeback_sp = i.operands.find("sp!") != std::string::npos;
    if (m == "push" || m == "vpush" || (writeback_sp && (m.rfind("stmdb", 0) == 0 || m.rfind("stmfd", 0) == 0 ||
                                                          m.rfind("vstmdb", 0) == 0))) {
      f.frame_bytes += register_list_bytes(i.operands);
      continue;
    }
    if (m == "pop" || m == "vpop" || (writeback_sp && (m.rfind("ldm", 0) == 0 || m.rfind("vldm", 0) == 0))) continue;
    // Pre-indexed store with writeback below sp: "[sp, #-N]!".
    if (i.operands.find("[sp, #-") != std::string::npos && i.operands.find("]!") != std::string::npos &&
        m.rfind("str", 0) == 0) {
      long n = 0;
      immediate(i.operands.substr(i.operands.find("[sp")), n);
      f.frame_bytes += static_cast<std::uint32_t>(-n);
      continue;
    }
    // Post-indexed load from sp, "[sp], #N": a pop.
    if (i.operands.find("[sp], #") != std::string::npos && m.rfind("ldr", 0) == 0) continue;
    const bool writes_sp = (op0 == "sp" && m.rfind("cmp", 0) != 0 && m.rfind("cmn", 0) != 0 && m.rfind("tst", 0) != 0 &&
                            m.rfind("teq", 0) != 0 && m.rfind("str", 0) != 0) ||
                           writeback_sp || (m == "msr" && op0.find("sp") != std::string::npos) ||
                           i.operands.find("[sp], #-") != std::string::npos ||
                           (i.operands.find("[sp, #") != std::string::npos && i.operands.find("]!") != std::string::npos);
    if (!writes_sp) continue;
    long n = 0;
    const bool has_imm = immediate(i.operands, n);
    const bool sub = m == "sub" || m == "subw" || m == "subs";
    const bool add = m == "add" || m == "addw" || m == "adds";
    if (has_imm && (sub || add) && i.operands.find(", r") == std::string::npos) {
      const long decrement = sub ? n : -n;
      if (decrement > 0) f.frame_bytes += static_cast<std::uint32_t>(decrement);
      continue;
    }
    if (f.unbounded.empty()) f.unbounded = "sp changed by an amount the disassembly does not give (" + text + ")";
  }
  // An unconditional transfer at the end (or a call, which ends a function only when its
  // callee does not return) means no fall-through into the next function.
  if (last != nullptr && !next_function.empty()) {
    const std::string kind = branch_kind(last->mnemonic);
    const std::string m = base_mnemonic(last->mnemonic);
    const bool ends = kind == "bl" || kind == "blx" || m == "b" || m == "bx" || m == "udf" || m == "bkpt" ||
                      first_operand(last->operands) == "pc" || last->operands.find("pc}") != std::string::npos;
    if (!ends) f.callees.insert(next_function);
  }
}

}  // namespace

Graph read_disassembly(std::istream& text, const std::string& origin) {
  struct Body {
    Function f;
    std::uint32_t begin = 0;
    std::vector<Insn> insns;
  };
  std::vector<Body> bodies;
  std::string line;
  while (std::getline(text, line)) {
    // "0003026c <__udivmoddi4>:" starts a function.
    const std::size_t open = line.find(" <");
    std::uint32_t address = 0;
    if (open != std::string::npos && line.size() > open + 4 && line.compare(line.size() - 2, 2, ">:") == 0 &&
        parse_hex(line.substr(0, open), address)) {
      Body b;
      b.f.symbol = line.substr(open + 2, line.size() - 2 - (open + 2));
      b.f.display = b.f.symbol;
      b.f.where = origin + " at 0x" + line.substr(0, open);
      b.f.source = FrameSource::kDisassembly;
      b.begin = address;
      bodies.push_back(std::move(b));
      continue;
    }
    // "   3026c:\tstmdb\tsp!, {r4, lr}": address, mnemonic, operands.
    const std::size_t colon = line.find(":\t");
    if (bodies.empty() || colon == std::string::npos || !parse_hex(trim(line.substr(0, colon)), address)) continue;
    const std::string rest = line.substr(colon + 2);
    const std::size_t tab = rest.find('\t');
    const std::string mnemonic = rest.substr(0, tab);
    std::string operands = tab == std::string::npos ? "" : rest.substr(tab + 1);
    // Comments: "@ 0x80000000", "; (mov r8, r8)".
    for (const char* c : {"\t@", " @ ", "\t;", " ; "}) {
      if (const std::size_t p = operands.find(c); p != std::string::npos) operands.erase(p);
    }
    bodies.back().insns.push_back({trim(line.substr(0, colon)), trim(mnemonic), trim(operands)});
  }
  if (bodies.empty()) throw std::runtime_error(origin + ": no function in the disassembly (not objdump -d output?)");
  // Data objects in a code section (constants placed with .text) have no instruction: they
  // are neither callees nor fall-through targets.
  std::vector<Body*> code;
  for (Body& b : bodies) {
    if (std::any_of(b.insns.begin(), b.insns.end(), [](const Insn& i) { return is_instruction(i.mnemonic); })) {
      code.push_back(&b);
    }
  }
  Starts starts;
  for (const Body* b : code) starts.emplace(b->begin, b->f.symbol);
  Graph graph;
  for (std::size_t k = 0; k < code.size(); ++k) {
    Body& b = *code[k];
    // The function ends where the next symbol (code or data) starts.
    std::uint32_t end = 0xFFFFFFFFu;
    for (const Body& other : bodies) {
      if (other.begin > b.begin && other.begin < end) end = other.begin;
    }
    const bool adjacent = k + 1 < code.size() && code[k + 1]->begin == end;
    analyse(b.f, b.begin, end, b.insns, adjacent ? code[k + 1]->f.symbol : "", starts);
    merge_into(graph, std::move(b.f));
  }
  return graph;
}

}  // namespace tauguard::replay::stack
