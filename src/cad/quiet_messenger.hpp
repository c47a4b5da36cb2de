// SPDX-License-Identifier: Apache-2.0
// OpenCASCADE prints its translators' warnings and statistics on stdout; asmplan's output is
// its own. While one of these lives, the default messenger has no printer.
#pragma once

#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>

namespace asmplan {

struct QuietMessenger {
    QuietMessenger() {
        const Handle(Message_Messenger)& m = Message::DefaultMessenger();
        printers = m->Printers();
        m->RemovePrinters(STANDARD_TYPE(Message_Printer));
    }
    ~QuietMessenger() {
        const Handle(Message_Messenger)& m = Message::DefaultMessenger();
        for (Message_SequenceOfPrinters::Iterator it(printers); it.More(); it.Next()) m->AddPrinter(it.Value());
    }
    QuietMessenger(const QuietMessenger&) = delete;
    QuietMessenger& operator=(const QuietMessenger&) = delete;
    Message_SequenceOfPrinters printers;
};

}  // namespace asmplan
